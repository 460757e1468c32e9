#!/usr/bin/python3
"""Stress-tests the construction planner on real meshes: voxelises CGAL's sample meshes (Debian's
libcgal-demo, extracted by the test build into build/tests/data/cgal) to targets of 1-3 thousand
voxels, stood up (they are y-up) with the floating bits dropped, and builds each with every team
count in 1..T and 1 and 4 default depots (paper order: the meshes overhang, which the sorted order
refuses). Reports every build that failed (stalled or could not get its robots home) or beat its
printed lower bound, and checks one plan per mesh with `voxplan verify-plan`; exit 1 if any.

The targets keep no base, so the default site grows to hold every team (a voxelised JSON lists
its base; `plan` would then hold extra teams back instead).

  scripts/stress_meshes.py [--voxplan build/apps/voxplan] [--meshes build/tests/data/cgal]
      [--teams 32] [--depots 1,4] [--verify-teams 16] [--jobs 2]
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from random_targets import plan_and_verify  # noqa: E402

# (mesh, resolution, extra voxelize options): 941 to 2,782 voxels.
MESHES = [
    ("bunny00.off", 24, []),
    ("armadillo.off", 24, []),
    ("knot1.off", 24, []),
    ("cheese.off", 16, []),
]


def voxelise(voxplan, source, resolution, extra, out):
    done = subprocess.run([voxplan, "voxelize", str(source), "--resolution", str(resolution),
                           "--rotate", "90,0,0", "--keep", "grounded", *extra, "-o", str(out)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"voxelize {source.name} failed: {done.stderr.strip()}")
    scenario = json.load(open(out))
    scenario.pop("base", None)  # the default site, grown for the robots
    scenario["name"] = f"{source.stem}_r{resolution}"
    json.dump(scenario, open(out, "w"))
    return len(scenario["voxels"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxplan", default="build/apps/voxplan")
    parser.add_argument("--meshes", default="build/tests/data/cgal")
    parser.add_argument("--teams", type=int, default=32)
    parser.add_argument("--depots", default="1,4")
    parser.add_argument("--verify-teams", type=int, default=16)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    started = time.time()
    with tempfile.TemporaryDirectory() as directory:
        files, sizes = [], {}
        for mesh, resolution, extra in MESHES:
            source = Path(args.meshes) / mesh
            if not source.exists():
                sys.exit(f"{source}: missing (build the tests first: it is extracted there)")
            out = Path(directory) / f"{source.stem}_r{resolution}.json"
            sizes[out.stem] = voxelise(args.voxplan, source, resolution, extra, out)
            files.append(str(out))
        table = Path(directory) / "meshes.csv"
        sweep = subprocess.run([args.voxplan, "sweep", *files, "--teams", f"1..{args.teams}",
                                "--orders", "paper", "--depots", args.depots,
                                "--jobs", str(args.jobs), "--csv", str(table)],
                               capture_output=True, text=True)
        failed = [line for line in sweep.stderr.splitlines() if line.startswith("voxplan: failed")]
        if sweep.returncode not in (0, 1) or (sweep.returncode == 1) != bool(failed):
            sys.exit(f"voxplan sweep failed ({sweep.returncode}): {sweep.stderr.strip()[-500:]}")
        rows = list(csv.DictReader(open(table)))
        below = [f"{r['scenario']}, {r['teams']} teams, {r['depots']} depots: built in "
                 f"{r['makespan']} steps, below its bound {r['lower_bound']}"
                 for r in rows if int(r["makespan"]) < int(r["lower_bound"])]
        refused = []
        for path in files:
            _, problem = plan_and_verify(args.voxplan, path, "paper", args.verify_teams,
                                         ["--depots", args.depots.split(",")[-1], "--all-teams",
                                          "--no-baseline"])
            if problem:
                refused.append(problem)
        builds = len(files) * args.teams * len(args.depots.split(","))
        print(f"{len(files)} meshes ({', '.join(f'{k} {v} voxels' for k, v in sizes.items())}), "
              f"teams 1..{args.teams}, depots {args.depots}: {builds} builds, {len(rows)} rows, "
              f"{len(failed)} failed, {len(below)} below their bound; "
              f"{len(files) - len(refused)} of {len(files)} plans ({args.verify_teams} teams) "
              f"verified valid; {time.time() - started:.0f} s")
        for line in failed + below + refused:
            print(line)
        slowest = sorted(rows, key=lambda r: -float(r["planning_seconds"]))[:3]
        for r in slowest:
            print(f"slowest: {r['scenario']}, {r['teams']} teams, {r['depots']} depots: "
                  f"{float(r['planning_seconds']):.1f} s, {r['makespan']} steps")
    return 1 if failed or below or refused else 0


if __name__ == "__main__":
    sys.exit(main())
