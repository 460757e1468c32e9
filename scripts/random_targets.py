"""Seeded random targets for the construction experiments, and running voxplan on them: shared by
compare_orders_on_terrain.py and stress_construction.py."""
import json
import subprocess
from pathlib import Path


def heightmap(rng, index):
    """A square footprint of 5..8 cells a side, each column 0..6 voxels high (no overhangs)."""
    side = rng.randint(5, 8)
    voxels = []
    for y in range(side):
        for x in range(side):
            voxels += [[x, y, z] for z in range(1, rng.randint(0, 6) + 1)]
    if not voxels:
        voxels = [[0, 0, 1]]
    return {"name": f"terrain{index}",
            "description": f"random heightmap {side}x{side}, columns 0-6 high",
            "voxels": voxels}


def growth(rng, index):
    """Random voxels grown from one base cell, one face-neighbour at a time (upwards twice as often
    as in any other direction), on a square footprint of 5..9 cells, at most 7 high: overhangs."""
    size, side = rng.randint(60, 160), rng.randint(5, 9)
    cells = {(rng.randrange(side), rng.randrange(side), 1)}
    steps = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, 1), (0, 0, -1)]
    while len(cells) < size:
        x, y, z = rng.choice(sorted(cells))
        dx, dy, dz = rng.choice(steps)
        c = (x + dx, y + dy, z + dz)
        if 0 <= c[0] < side and 0 <= c[1] < side and 1 <= c[2] <= 7:
            cells.add(c)
    return {"name": f"growth{index}", "description": f"random growth, {size} voxels",
            "voxels": [list(c) for c in sorted(cells)]}


def write_targets(directory, targets):
    """Writes each target as DIRECTORY/NAME.json; returns the paths, in order."""
    paths = []
    for target in targets:
        path = Path(directory) / f"{target['name']}.json"
        path.write_text(json.dumps(target))
        paths.append(str(path))
    return paths


def plan_and_verify(voxplan, scenario, order, teams, extra=()):
    """Plans SCENARIO with `voxplan plan` (and the EXTRA arguments) and checks the plan with
    `voxplan verify-plan`. Returns (plan's stdout, None) for a valid plan, (None, None) when the
    sorted order refuses an overhang, and (None, reason) for anything else: a failed build or a
    refused plan."""
    plan = f"{scenario}.{order}.plan.json"
    built = subprocess.run([voxplan, "plan", scenario, "--teams", str(teams), "--order", order,
                            "--plan", plan, *extra], capture_output=True, text=True)
    if built.returncode != 0:
        if order == "sorted" and "overhang" in built.stderr:
            return None, None
        return None, f"{Path(scenario).name}, {order}: {built.stderr.strip()}"
    check = subprocess.run([voxplan, "verify-plan", scenario, plan], capture_output=True, text=True)
    if "verdict: valid" not in check.stdout:
        return None, f"{Path(plan).name}: {check.stdout.strip()}"
    return built.stdout, None
