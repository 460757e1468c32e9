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
import json
import random
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path


def heightmap(rng, index):
    """A square footprint of 5..8 cells a side, each column 0..6 voxels high."""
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
    with tempfile.TemporaryDirectory() as directory:
        files = []
        for i in range(args.terrains):
            path = Path(directory) / f"terrain{i}.json"
            path.write_text(json.dumps(heightmap(rng, i)))
            files.append(str(path))
        run([args.voxplan, "sweep", *files, "--teams", f"1..{args.teams}", "--jobs", str(args.jobs),
             "--csv", args.csv])
        verified = 0
        idle = {"paper": [], "sorted": []}  # cargo robots' share of the build parked at home
        for path in files:
            for order in ("paper", "sorted"):
                plan = path + f".{order}.plan.json"
                out = run([args.voxplan, "plan", path, "--teams", str(args.verify_teams),
                           "--order", order, "--plan", plan])
                at_home = re.search(r"^cargo .*at endpoint\s+([0-9.]+)%", out, re.MULTILINE)
                if at_home:
                    idle[order].append(float(at_home.group(1)))
                if "verdict: valid" not in run([args.voxplan, "verify-plan", path, plan]):
                    sys.exit(f"{plan}: the verifier refused the plan")
                verified += 1

    rows = list(csv.DictReader(open(args.csv)))
    build = {(r["scenario"], r["order"], int(r["teams"])): int(r["makespan"]) for r in rows}
    voxels = {}
    rng = random.Random(args.seed)
    for i in range(args.terrains):
        voxels[f"terrain{i}"] = len(heightmap(rng, i)["voxels"])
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
