"""The Python module, as a CAD tool calls it: arrays in and out, the CLI's results, cancel, Ctrl-C,
the GIL released. Run by ctest with Debian's /usr/bin/python3 (numpy, pytest)."""
import json
import os
import re
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import voxplan

SOURCE = os.environ["VOXPLAN_SOURCE_DIR"]
BINARY = os.environ["VOXPLAN_BINARY"]
CGAL_DATA = os.environ.get("VOXPLAN_CGAL_DATA", "")


def example(name):
    return os.path.join(SOURCE, "examples", name)


def box_mesh(sx, sy, sz):
    """A closed, outward-oriented box [0, sx] x [0, sy] x [0, sz] as vertex and triangle arrays."""
    v = np.array([[(i & 1) * sx, ((i >> 1) & 1) * sy, ((i >> 2) & 1) * sz] for i in range(8)], float)
    quads = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
    t = np.array([tri for a, b, c, d in quads for tri in ((a, b, c), (a, c, d))], np.int32)
    return v, t


def cli(*args):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, check=True)


def test_a_mesh_in_memory_is_voxelised_as_its_file(tmp_path):
    v, t = box_mesh(3.0, 2.0, 4.0)
    cells = voxplan.voxelize(v, t, pitch=1.0)
    assert cells.dtype == np.int32 and cells.shape == (24, 3)
    assert cells[:, 2].min() == 1
    off = tmp_path / "box.off"
    off.write_text("OFF\n8 12 0\n" + "".join(f"{a} {b} {c}\n" for a, b, c in v)
                   + "".join(f"3 {a} {b} {c}\n" for a, b, c in t))
    assert np.array_equal(voxplan.voxelize_file(str(off), pitch=1.0), cells)
    scenario = tmp_path / "box.json"
    cli("voxelize", str(off), "--pitch", "1", "-o", str(scenario))
    assert np.array_equal(voxplan.read_voxels(str(scenario)), cells)


def test_up_y_stands_a_y_up_mesh_on_the_base():
    v, t = box_mesh(2.0, 5.0, 3.0)  # 5 units along y: its height when y is up
    upright = voxplan.voxelize(v, t, pitch=1.0, up="y")
    assert upright[:, 2].max() - upright[:, 2].min() + 1 == 5
    lying = voxplan.voxelize(v, t, pitch=1.0)
    assert lying[:, 2].max() - lying[:, 2].min() + 1 == 3


def test_repair_is_reported_as_data():
    v, t = box_mesh(2.0, 2.0, 2.0)
    with pytest.raises(voxplan.Error, match="inconsistently oriented"):
        voxplan.voxelize(v, np.vstack([t[:-1], t[-1:, ::-1]]), pitch=1.0)
    result = voxplan.voxelize_mesh(v, t[:, ::-1].copy(), pitch=1.0, repair=True)
    assert result.cells.shape == (8, 3)
    assert any("bound a volume" in r for r in result.repairs), result.repairs
    assert result.pitch == 1.0


def test_bad_meshes_and_arrays_raise_clear_errors():
    v, t = box_mesh(2.0, 2.0, 2.0)
    with pytest.raises(voxplan.Error, match="not closed: 3 border edges"):
        voxplan.voxelize(v, t[:-1], pitch=1.0)
    v[0, 0] = np.inf
    with pytest.raises(voxplan.Error, match="not a finite number"):
        voxplan.voxelize(v, t, pitch=1.0)
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        voxplan.voxelize(np.zeros((4, 2)), t, pitch=1.0)
    with pytest.raises(voxplan.Error, match="exactly one of a grid resolution or a pitch"):
        voxplan.voxelize(*box_mesh(1.0, 1.0, 1.0))
    with pytest.raises(voxplan.Error, match="not connected to the base"):
        voxplan.build_order(np.array([[0, 0, 1], [5, 5, 5]]))
    with pytest.raises(ValueError, match="teams must be at least 1"):
        voxplan.plan(np.array([[0, 0, 1]]), teams=0)


def test_build_order_is_the_clis(tmp_path):
    voxels = voxplan.read_voxels(example("bridge_with_curtain.json"))
    order = voxplan.build_order(voxels)
    assert order.order.shape == voxels.shape and order.node_of.shape == (len(voxels),)
    assert order.nodes == len(order.levels) > 1
    out = tmp_path / "order.json"
    cli("order", example("bridge_with_curtain.json"), "--json", str(out))
    assert json.loads(order.to_json())["nodes"] == json.loads(out.read_text())["nodes"]
    assert json.loads(order.to_json())["order"] == json.loads(out.read_text())["order"]


@pytest.mark.parametrize("seed", [0, 3])
def test_a_plan_is_the_clis_byte_for_byte(tmp_path, seed):
    out = tmp_path / "plan.json"
    cli("plan", example("block_6x6x6.json"), "--teams", "4", "--seed", str(seed), "--no-baseline",
        "--quiet", "--plan", str(out))
    from_file = voxplan.plan_file(example("block_6x6x6.json"), teams=4, seed=seed)
    assert from_file.to_json() == out.read_text()
    from_arrays = voxplan.plan(voxplan.read_voxels(example("block_6x6x6.json")), teams=4, seed=seed,
                               name="block_6x6x6")
    assert from_arrays.to_json() == out.read_text()
    assert from_file.makespan == json.loads(out.read_text())["makespan"]
    assert from_file.build_time >= from_file.lower_bound > 0
    # Poses as runs, as --plan-poses runs writes them.
    runs = tmp_path / "runs.json"
    cli("plan", example("block_6x6x6.json"), "--teams", "4", "--seed", str(seed), "--no-baseline",
        "--quiet", "--plan-poses", "runs", "--plan", str(runs))
    assert from_file.to_json(poses="runs") == runs.read_text()
    assert all("pose_runs" in r and "poses" not in r for r in json.loads(runs.read_text())["robots"])
    assert from_file.to_json(poses="steps") == out.read_text()
    with pytest.raises(ValueError, match="poses must be"):
        from_file.to_json(poses="every")
    # The same runs as arrays: each robot's poses, expanded by their steps, are its poses by step.
    for by_step, by_run, written in zip(from_file.robots, from_file.robot_runs,
                                        json.loads(runs.read_text())["robots"]):
        assert by_run["id"] == by_step["id"] and len(by_run["from"]) == len(written["pose_runs"])
        assert list(by_run["from"]) == [r["t"] for r in written["pose_runs"]]
        lengths = np.diff(np.append(by_run["from"], len(by_step["poses"])))
        assert (np.repeat(by_run["poses"], lengths, axis=0) == by_step["poses"]).all()
        assert len(by_run["poses"]) < len(by_step["poses"])


def test_the_depot_lead_and_claims_ahead_are_the_clis(tmp_path):
    out = tmp_path / "plan.json"
    cli("plan", example("block_6x6x6.json"), "--teams", "6", "--depot-lead", "24",
        "--claim-ahead", "48", "--no-baseline", "--quiet", "--plan", str(out))
    p = voxplan.plan_file(example("block_6x6x6.json"), teams=6, seed=1, depot_lead=24,
                          claim_ahead=48)
    assert p.to_json() == out.read_text()
    assert p.to_json() != voxplan.plan_file(example("block_6x6x6.json"), teams=6, seed=1).to_json()
    scenario = open(example("block_6x6x6.json")).read()
    assert voxplan.verify_plan(scenario, p.to_json()) == (True, "valid")
    with pytest.raises(ValueError, match="claim_ahead"):
        voxplan.plan_file(example("block_6x6x6.json"), teams=1, claim_ahead=-1)


def test_relays_by_choice_are_the_clis(tmp_path):
    out = tmp_path / "plan.json"
    cli("plan", example("block_6x6x6.json"), "--teams", "2", "--relay-moves", "8",
        "--no-baseline", "--quiet", "--plan", str(out))
    p = voxplan.plan_file(example("block_6x6x6.json"), teams=2, relay_moves=8)
    assert p.to_json() == out.read_text()
    direct = voxplan.plan_file(example("block_6x6x6.json"), teams=2)
    assert p.moves["cargo"] < direct.moves["cargo"]
    scenario = open(example("block_6x6x6.json")).read()
    assert voxplan.verify_plan(scenario, p.to_json()) == (True, "valid")
    with pytest.raises(ValueError, match="relay_moves"):
        voxplan.plan_file(example("block_6x6x6.json"), teams=1, relay_moves=17)


def test_the_yield_hold_is_the_clis(tmp_path):
    out = tmp_path / "plan.json"
    cli("plan", example("block_6x6x6.json"), "--teams", "6", "--way-home", "yield",
        "--yield-hold", "0", "--no-baseline", "--quiet", "--plan", str(out))
    p = voxplan.plan_file(example("block_6x6x6.json"), teams=6, seed=1, way_home="yield",
                          yield_hold=0)
    assert p.to_json() == out.read_text()
    scenario = open(example("block_6x6x6.json")).read()
    assert voxplan.verify_plan(scenario, p.to_json()) == (True, "valid")
    with pytest.raises(ValueError, match="yield_hold"):
        voxplan.plan_file(example("block_6x6x6.json"), teams=1, yield_hold=-1)


def test_the_slice_seed_is_the_clis(tmp_path):
    out = tmp_path / "plan.json"
    cli("plan", example("block_6x6x6.json"), "--teams", "4", "--slice-seed", "central",
        "--no-baseline", "--quiet", "--plan", str(out))
    p = voxplan.plan_file(example("block_6x6x6.json"), teams=4, seed=1, slice_seed="central")
    assert p.to_json() == out.read_text()
    first = voxplan.plan_file(example("block_6x6x6.json"), teams=4, seed=1, slice_seed="first")
    assert first.to_json() != p.to_json()  # the 6 x 6 layers start at a corner, not the centre
    scenario = open(example("block_6x6x6.json")).read()
    assert voxplan.verify_plan(scenario, p.to_json()) == (True, "valid")
    with pytest.raises(ValueError, match="slice_seed"):
        voxplan.plan_file(example("block_6x6x6.json"), teams=1, slice_seed="centre")


def test_the_claim_spacing_is_the_clis(tmp_path):
    out = tmp_path / "plan.json"
    cli("plan", example("block_6x6x6.json"), "--teams", "8", "--claim-spacing", "1",
        "--no-baseline", "--quiet", "--plan", str(out))
    p = voxplan.plan_file(example("block_6x6x6.json"), teams=8, seed=1, claim_spacing=1)
    assert p.to_json() == out.read_text()
    assert p.to_json() != voxplan.plan_file(example("block_6x6x6.json"), teams=8, seed=1).to_json()
    # Eight teams are below the automatic spacing's team count: None is the same as 0.
    assert voxplan.plan_file(example("block_6x6x6.json"), teams=8, seed=1,
                             claim_spacing=0).to_json() == \
        voxplan.plan_file(example("block_6x6x6.json"), teams=8, seed=1).to_json()
    scenario = open(example("block_6x6x6.json")).read()
    assert voxplan.verify_plan(scenario, p.to_json()) == (True, "valid")
    with pytest.raises(ValueError, match="claim_spacing"):
        voxplan.plan_file(example("block_6x6x6.json"), teams=1, claim_spacing=-1)


def test_the_way_home_is_the_clis(tmp_path):
    scenario = open(example("block_6x6x6.json")).read()
    plans = {}
    for way in ("joint", "separate", "yield", "auto"):
        out = tmp_path / f"plan_{way}.json"
        cli("plan", example("block_6x6x6.json"), "--teams", "4", "--way-home", way,
            "--no-baseline", "--quiet", "--plan", str(out))
        plans[way] = voxplan.plan_file(example("block_6x6x6.json"), teams=4, seed=1,
                                       way_home=way).to_json()
        assert plans[way] == out.read_text()
        assert voxplan.verify_plan(scenario, plans[way]) == (True, "valid")
    # The ways plan differently here, so the equalities above say the option is passed on.
    assert plans["joint"] != plans["separate"] != plans["yield"] != plans["joint"]
    # auto, the default, is separate under 1,000 voxels (this block has 216).
    assert plans["auto"] == plans["separate"]
    assert voxplan.plan_file(example("block_6x6x6.json"), teams=4, seed=1).to_json() == \
        plans["auto"]
    with pytest.raises(ValueError, match="way_home"):
        voxplan.plan_file(example("block_6x6x6.json"), teams=1, way_home="teleport")


def test_the_verifier_accepts_a_plan_and_refuses_a_broken_one():
    scenario = open(example("four_pillars_3x3x6.json")).read()
    p = voxplan.plan_file(example("four_pillars_3x3x6.json"), teams=2)
    assert voxplan.verify_plan(scenario, p.to_json()) == (True, "valid")
    plan = json.loads(p.to_json())
    plan["events"] = [e for e in plan["events"] if e["type"] != "place"][:]
    valid, message = voxplan.verify_plan(scenario, json.dumps(plan))
    assert not valid and message


def test_robots_and_events_come_as_arrays():
    p = voxplan.plan_file(example("four_pillars_3x3x6.json"), teams=2)
    robots = p.robots
    assert len(robots) == 6
    soll_e = robots[0]
    assert soll_e["kind"] == "soll-e" and soll_e["poses"].shape == (p.makespan + 1, 2, 4)
    bolter = robots[2]
    assert bolter["kind"] == "mmic-i" and bolter["poses"].shape == (p.makespan + 1, 3)
    places = [e for e in p.events if e["type"] == "place"]
    assert len(places) == 216 and all(e["team"] in (0, 1) for e in places)


def big_block():
    return np.array([[x, y, z] for z in range(1, 9) for y in range(12) for x in range(12)])


def test_progress_reports_and_cancel_returns_at_once():
    seen = []
    voxplan.plan_file(example("four_pillars_3x3x6.json"), teams=2, progress=lambda p, f: seen.append((p, f)))
    assert seen and all(p == "plan" for p, _ in seen)
    assert [f for _, f in seen] == sorted(f for _, f in seen)
    asked = []

    def stop_at_a_third(phase, fraction):
        if fraction >= 0.33:
            asked.append(time.perf_counter())
            return False
        return True

    started = time.perf_counter()
    with pytest.raises(voxplan.Cancelled):
        voxplan.plan(big_block(), teams=8, progress=stop_at_a_third)
    latency = time.perf_counter() - asked[0]
    print(f"cancel returned {latency * 1000:.1f} ms after the callback said stop "
          f"({time.perf_counter() - started:.2f} s into the plan)")
    assert latency < 1.0  # generous: it returns from the callback's own call


def test_the_moves_are_the_clis_and_the_runs():
    # No seed on either side: the module's default seed is the CLI's (1).
    out = cli("plan", example("block_6x6x6.json"), "--teams", "3", "--no-baseline").stdout
    total, cargo, crane, bolter = map(int, re.search(
        r"moves +(\d+) \(cargo (\d+), crane (\d+), bolter (\d+);", out).groups())
    p = voxplan.plan_file(example("block_6x6x6.json"), teams=3)
    assert p.moves == {"cargo": cargo, "crane": crane, "bolter": bolter}
    assert total == cargo + crane + bolter
    changes = {"cargo": 0, "crane": 0, "bolter": 0}
    for robot in p.robot_runs:
        changes[robot["role"]] += len(robot["from"]) - 1
    assert changes == p.moves and cargo > crane > 0


def test_ctrl_c_interrupts_a_long_plan():
    # 4,608 voxels: about 2.4 s with 8 teams, well past the signal (big_block's 1,152 took about
    # 0.5 s, the signal's own delay, and the signal could come after the plan had returned).
    longer_block = np.array([[x, y, z] for z in range(1, 9) for y in range(24) for x in range(24)])
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        voxplan.plan(longer_block, teams=8)
    assert time.perf_counter() - started < 10
    timer.join()


def test_the_gil_is_released_while_planning():
    ticks = 0
    done = threading.Event()
    worker = threading.Thread(target=lambda: (voxplan.plan(big_block()[:600], teams=4), done.set()))
    worker.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert ticks > 10


def test_voxel_files_round_trip(tmp_path):
    voxels = voxplan.read_voxels(example("fig3_hanging_layers.json"))
    for name in ("a.vox", "a.binvox", "a.txt", "a.json"):
        path = str(tmp_path / name)
        voxplan.write_voxels(voxels, path)
        back = voxplan.read_voxels(path)
        assert sorted(map(tuple, back - back.min(axis=0))) == sorted(map(tuple, voxels - voxels.min(axis=0)))


def test_voxels_go_back_into_cad_as_meshes(tmp_path):
    v, t = box_mesh(2.0, 5.0, 3.0)
    v += [10.0, 20.0, 30.0]
    result = voxplan.voxelize_mesh(v, t, pitch=0.5, up="y")
    path = str(tmp_path / "box.stl")
    result.write_mesh(path)
    back = voxplan.voxelize_file(path, pitch=0.5, up="y")
    assert sorted(map(tuple, back)) == sorted(map(tuple, result.cells))
    p = voxplan.plan(result.cells, teams=2)
    obj = tmp_path / "box.obj"
    voxplan.write_mesh(result.cells, str(obj), colour="team", plan_json=p.to_json())
    assert "usemtl team_1" in obj.read_text() and (tmp_path / "box.mtl").exists()


def test_a_sweep_is_the_clis(tmp_path):
    out = tmp_path / "sweep.csv"
    cli("sweep", example("four_pillars_3x3x6.json"), "--teams", "1..3", "--csv", str(out), "--jobs", "2")
    ours = voxplan.sweep([example("four_pillars_3x3x6.json")], teams=(1, 3), jobs=2)

    def rows(text):  # every column but planning_seconds (wall time)
        lines = text.strip().splitlines()
        drop = lines[0].split(",").index("planning_seconds")
        return [[v for k, v in enumerate(line.split(",")) if k != drop] for line in lines]

    assert rows(ours) == rows(out.read_text())
    assert len(rows(ours)) == 1 + 2 * 3
    with pytest.raises(voxplan.Cancelled):
        voxplan.sweep([example("four_pillars_3x3x6.json")], teams=(1, 3), progress=lambda p, f: False)
