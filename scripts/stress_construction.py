#!/usr/bin/python3
"""Stress-tests the construction planner: builds many random targets with both orders and every
team count in 1..T, and reports every build that stalled (exit 1 if any did).

Targets, seeded: heightmaps (as in compare_orders_on_terrain.py: columns 0..6 high on a square
footprint of 5..8 cells) and random growths (60..160 voxels grown face by face from one base cell,
up to 7 high, with overhangs, which the sorted order refuses: those runs are skipped, not failed).
Each run's plan at one team count per target is also checked with `voxplan verify-plan`.

  scripts/stress_construction.py [--voxplan build/apps/voxplan] [--heightmaps 40]
      [--growths 30] [--teams 10] [--verify-teams 4] [--seed 2026] [--jobs 2]
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_orders_on_terrain import heightmap  # noqa: E402


def growth(rng, index):
    """Random voxels grown from one base cell, one face-neighbour at a time (upwards twice as often
    as in any other direction), on a square footprint of 5..9 cells, at most 7 high."""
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxplan", default="build/apps/voxplan")
    parser.add_argument("--heightmaps", type=int, default=40)
    parser.add_argument("--growths", type=int, default=30)
    parser.add_argument("--teams", type=int, default=10)
    parser.add_argument("--verify-teams", type=int, default=4)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()

    rng = random.Random(args.seed)
    targets = [heightmap(rng, i) for i in range(args.heightmaps)]
    targets += [growth(rng, i) for i in range(args.growths)]
    with tempfile.TemporaryDirectory() as directory:
        files = []
        for target in targets:
            path = Path(directory) / f"{target['name']}.json"
            path.write_text(json.dumps(target))
            files.append(str(path))
        sweep = subprocess.run([args.voxplan, "sweep", *files, "--teams", f"1..{args.teams}",
                                "--jobs", str(args.jobs), "--csv", str(Path(directory) / "s.csv")],
                               capture_output=True, text=True)
        lines = sweep.stderr.splitlines()
        failed = [line for line in lines if line.startswith("voxplan: failed")]
        skipped = [line for line in lines if line.startswith("voxplan: skipped")]
        if sweep.returncode not in (0, 1) or (sweep.returncode == 1) != bool(failed):
            sys.exit(f"voxplan sweep failed ({sweep.returncode}): {sweep.stderr.strip()[-500:]}")
        verified = refused = 0
        for path in files:
            for order in ("paper", "sorted"):
                plan = path + f".{order}.plan.json"
                built = subprocess.run([args.voxplan, "plan", path, "--teams",
                                        str(args.verify_teams), "--order", order, "--plan", plan],
                                       capture_output=True, text=True)
                if built.returncode != 0:
                    continue  # an overhang the sorted order refuses, or a stall counted above
                check = subprocess.run([args.voxplan, "verify-plan", path, plan],
                                       capture_output=True, text=True)
                if "verdict: valid" in check.stdout:
                    verified += 1
                else:
                    refused += 1
                    print(f"{Path(plan).name}: {check.stdout.strip()}")
    builds = len(targets) * 2 * args.teams
    print(sweep.stdout.strip())
    print(f"{len(targets)} targets ({args.heightmaps} heightmaps, {args.growths} growths), "
          f"{builds} builds: {len(failed)} stalled, {len(skipped)} skipped (overhangs, sorted "
          f"order); {verified} plans ({args.verify_teams} teams) verified valid, {refused} refused")
    for line in failed:
        print(line)
    return 1 if failed or refused else 0


if __name__ == "__main__":
    sys.exit(main())
