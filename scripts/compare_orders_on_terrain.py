#!/usr/bin/python3
"""Compares the paper's order with the sorted one on random terrain: heightmaps (columns of random
height on a square footprint, no overhangs, so both orders can build them), seeded.

Writes the scenarios to a temporary directory, runs `voxplan sweep` on them (both orders, teams
1..T), verifies the plans of one team count per terrain with `voxplan plan --plan` and
`voxplan verify-plan`, writes the sweep's CSV and prints a Markdown summary (docs/results.md,
"Beyond the paper: terrain").

  scripts/compare_orders_on_terrain.py [--voxplan build/apps/voxplan] [--terrains 12]
      [--teams 12] [--verify-teams 8] [--seed 11] [--jobs 2] [--csv docs/terrain.csv]
      [--plot docs/figures/terrain.ratio.png]
"""
import argparse
import csv
import os
import random
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from random_targets import heightmap, plan_and_verify, write_targets  # noqa: E402


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({result.returncode}): {result.stderr.strip()}")
    return result.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxplan", default="build/apps/voxplan")
    parser.add_argument("--terrains", type=int, default=12)
    parser.add_argument("--teams", type=int, default=12)
    parser.add_argument("--verify-teams", type=int, default=8)
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--csv", default="docs/terrain.csv")
    parser.add_argument("--plot", default="docs/figures/terrain.ratio.png",
                        help="the ratio figure (PNG); empty for none")
    args = parser.parse_args()

    rng = random.Random(args.seed)
    terrains = [heightmap(rng, i) for i in range(args.terrains)]
    with tempfile.TemporaryDirectory() as directory:
        files = write_targets(directory, terrains)
        run([args.voxplan, "sweep", *files, "--teams", f"1..{args.teams}", "--jobs", str(args.jobs),
             "--csv", args.csv])
        verified = 0
        idle = {"paper": [], "sorted": []}  # cargo robots' share of the build parked at home
        for path in files:
            for order in ("paper", "sorted"):
                out, problem = plan_and_verify(args.voxplan, path, order, args.verify_teams)
                if out is None:
                    sys.exit(problem or f"{path}: the sorted order refused a heightmap")
                at_home = re.search(r"^cargo .*at endpoint\s+([0-9.]+)%", out, re.MULTILINE)
                if at_home:
                    idle[order].append(float(at_home.group(1)))
                verified += 1

    rows = list(csv.DictReader(open(args.csv)))
    build = {(r["scenario"], r["order"], int(r["teams"])): int(r["makespan"]) for r in rows}
    voxels = {t["name"]: len(t["voxels"]) for t in terrains}
    print(f"{verified} plans ({args.verify_teams} teams, both orders) verified valid; cargo robots "
          f"parked at home, median share of the build: paper "
          f"{statistics.median(idle['paper']):.1f} %, sorted {statistics.median(idle['sorted']):.1f} %\n")
    print("| terrain | voxels | " + " | ".join(f"{t}" for t in range(1, args.teams + 1)) + " |")
    print("| --- | ---: | " + " | ".join("---:" for _ in range(args.teams)) + " |")
    ratios = {t: [] for t in range(1, args.teams + 1)}
    for i in range(args.terrains):
        name = f"terrain{i}"
        cells = []
        for t in range(1, args.teams + 1):
            ratio = build[(name, "paper", t)] / build[(name, "sorted", t)]
            ratios[t].append(ratio)
            cells.append(f"{ratio:.2f}")
        print(f"| {name} | {voxels[name]} | " + " | ".join(cells) + " |")
    print("| **median** | | " + " | ".join(f"**{statistics.median(ratios[t]):.2f}**"
                                          for t in range(1, args.teams + 1)) + " |")
    if args.plot:
        plot(ratios, args.plot)


def plot(ratios, path):
    """The ratio paper / sorted against teams: the median and the range over the terrains."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    teams = sorted(ratios)
    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=120)
    ax.fill_between(teams, [min(ratios[t]) for t in teams], [max(ratios[t]) for t in teams],
                    alpha=0.25, label="range over the terrains")
    ax.plot(teams, [statistics.median(ratios[t]) for t in teams], marker="o", label="median")
    ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_xlabel("teams")
    ax.set_ylabel("build time, paper order / sorted order")
    ax.set_title(f"Random heightmaps ({len(ratios[teams[0]])} terrains)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
