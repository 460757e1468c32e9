"""The FreeCAD macro in a real FreeCAD (0.20, headless `freecadcmd`): the document gets one
coloured object per G_C node holding as many cubes as voxplan voxelises, lying on the mesh in its
own units, with the plan's figures. Run by ctest with Debian's /usr/bin/python3."""
import json
import os
import subprocess
import sys


def main():
    work = os.environ["VOXPLAN_FREECAD_WORK"]
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "freecad_result.json")
    if os.path.exists(out):
        os.remove(out)
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "freecad_script.py")
    env = dict(os.environ, VOXPLAN_FREECAD_OUT=out)
    run = subprocess.run(["freecadcmd", "-c", f"exec(open({script!r}).read())"], env=env,
                         capture_output=True, text=True, timeout=600)
    if not os.path.exists(out):
        print(run.stdout, run.stderr)
        sys.exit("FAIL: freecadcmd wrote no result")
    r = json.load(open(out))
    failures = 0

    def check(ok, what):
        nonlocal failures
        print(("ok   " if ok else "FAIL ") + what)
        failures += not ok

    check(r["cubes"] == r["voxels"] == r["expected_voxels"] > 100,
          f"{r['cubes']} cubes in the document = {r['expected_voxels']} voxels voxplan gives")
    check(r["nodes"] == r["node_property"] >= 1, f"{r['nodes']} objects, one per G_C node")
    check(len({tuple(round(c, 3) for c in colour) for colour in r["colours"]}) == r["nodes"],
          "each node has its own colour")
    check(r["makespan"] >= r["build_time"] >= r["lower_bound"] > 0 and r["teams"] == 3,
          f"plan figures: build {r['build_time']}, makespan {r['makespan']}, bound {r['lower_bound']}")
    p = r["pitch"]
    voxel, mesh = r["voxel_box"], r["mesh_box"]
    inside = all(voxel[i] >= mesh[i] - p and voxel[i + 3] <= mesh[i + 3] + p for i in range(3))
    check(inside, f"the voxels {[round(v, 4) for v in voxel]} lie on the mesh "
                  f"{[round(m, 4) for m in mesh]} (pitch {p:.4f}, mesh units)")
    covers = all(voxel[i + 3] - voxel[i] >= (mesh[i + 3] - mesh[i]) - 2 * p for i in range(3))
    check(covers, "and span it on every axis, within a cell")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
