#!/usr/bin/python3
"""Stress-tests the construction planner: builds many random targets with both orders and every
team count in 1..T, and reports every build that stalled (exit 1 if any did).

Targets, seeded (scripts/random_targets.py): heightmaps (columns 0..6 high on a square footprint
of 5..8 cells) and random growths (60..160 voxels grown face by face from one base cell,
up to 7 high, with overhangs, which the sorted order refuses: those runs are skipped, not failed).
Every build runs with each depot count of --depots (default 1, 2 and 4 default depots) and each
claim rule of --claims; a build faster than its printed lower bound is a failure too (the bound
would be wrong). Each target's plan at one team count and the largest depot count is also built
with `voxplan plan` and checked with `voxplan verify-plan` (exit 1 if one fails or is refused).

  scripts/stress_construction.py [--voxplan build/apps/voxplan] [--heightmaps 40]
      [--growths 30] [--teams 10] [--verify-teams 4] [--seed 2026] [--jobs 2]
      [--depots 1,2,4] [--claims ready] [--depot-lead L] [--claim-ahead S] [--relay-moves K] [--claim-spacing R]
      [--way-home auto|separate|joint|yield]
"""
import csv
import argparse
import os
import random
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from random_targets import growth, heightmap, plan_and_verify, write_targets  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxplan", default="build/apps/voxplan")
    parser.add_argument("--heightmaps", type=int, default=40)
    parser.add_argument("--growths", type=int, default=30)
    parser.add_argument("--teams", type=int, default=10)
    parser.add_argument("--verify-teams", type=int, default=4)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--depots", default="1,2,4")
    parser.add_argument("--claims", default="ready")
    parser.add_argument("--depot-lead", type=int, help="passed to voxplan (default: voxplan's)")
    parser.add_argument("--claim-ahead", type=int, help="passed to voxplan (default: voxplan's)")
    parser.add_argument("--relay-moves", type=int, help="passed to voxplan (default: voxplan's)")
    parser.add_argument("--claim-spacing", type=int, help="passed to voxplan (default: voxplan's)")
    parser.add_argument("--way-home", help="passed to voxplan (default: voxplan's)")
    args = parser.parse_args()
    tuning = []
    if args.depot_lead is not None:
        tuning += ["--depot-lead", str(args.depot_lead)]
    if args.claim_ahead is not None:
        tuning += ["--claim-ahead", str(args.claim_ahead)]
    if args.relay_moves is not None:
        tuning += ["--relay-moves", str(args.relay_moves)]
    if args.claim_spacing is not None:
        tuning += ["--claim-spacing", str(args.claim_spacing)]
    if args.way_home is not None:
        tuning += ["--way-home", args.way_home]
    depot_counts = args.depots.split(",")

    rng = random.Random(args.seed)
    targets = [heightmap(rng, i) for i in range(args.heightmaps)]
    targets += [growth(rng, i) for i in range(args.growths)]
    with tempfile.TemporaryDirectory() as directory:
        files = write_targets(directory, targets)
        table = Path(directory) / "s.csv"
        sweep = subprocess.run([args.voxplan, "sweep", *files, "--teams", f"1..{args.teams}",
                                "--depots", args.depots, "--claims", args.claims,
                                "--jobs", str(args.jobs), "--csv", str(table), *tuning],
                               capture_output=True, text=True)
        lines = sweep.stderr.splitlines()
        failed = [line for line in lines if line.startswith("voxplan: failed")]
        skipped = [line for line in lines if line.startswith("voxplan: skipped")]
        if sweep.returncode not in (0, 1) or (sweep.returncode == 1) != bool(failed):
            sys.exit(f"voxplan sweep failed ({sweep.returncode}): {sweep.stderr.strip()[-500:]}")
        rows = list(csv.DictReader(open(table)))
        below = [f"{r['scenario']}, {r['order']}, {r['teams']} teams, {r['depots']} depots: "
                 f"built in {r['makespan']} steps, below its bound {r['lower_bound']}"
                 for r in rows if int(r["makespan"]) < int(r["lower_bound"])]
        verified, refused = 0, []
        for path in files:
            for order in ("paper", "sorted"):
                out, problem = plan_and_verify(args.voxplan, path, order, args.verify_teams,
                                               ["--depots", depot_counts[-1], *tuning])
                verified += out is not None
                if problem:
                    refused.append(problem)
    builds = len(targets) * 2 * args.teams * len(depot_counts) * len(args.claims.split(","))
    print(sweep.stdout.strip())
    print(f"{len(targets)} targets ({args.heightmaps} heightmaps, {args.growths} growths), "
          f"depots {args.depots}, claims {args.claims}, {builds} builds: {len(failed)} stalled, "
          f"{len(skipped)} skipped (overhangs, sorted order), {len(below)} below their bound; "
          f"{verified} plans ({args.verify_teams} teams, {depot_counts[-1]} depots) verified "
          f"valid, {len(refused)} failed or refused")
    for line in failed + below + refused:
        print(line)
    return 1 if failed or below or refused else 0


if __name__ == "__main__":
    sys.exit(main())
