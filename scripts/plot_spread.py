#!/usr/bin/python3
"""The evaluation with spread (docs/results.md): from a `voxplan sweep` CSV over several seeds,
depot counts and claim rules, one PNG per scenario — left, one depot, both orders under both claim
rules; right, the default claim rule with 1, 2 and 4 depots — each line the median over the seeds
with the range shaded; and Markdown tables of the best build (median of the seeds) and of the ratio
paper / sorted.

    /usr/bin/python3 scripts/plot_spread.py docs/evaluation_spread.csv --out docs/figures

Needs Debian's python3-matplotlib.
"""
import argparse
import collections
import csv
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

NEEDED = {"scenario", "order", "teams", "makespan", "lower_bound", "depots", "seed", "claims"}


def read(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if not reader.fieldnames or not NEEDED <= set(reader.fieldnames):
            sys.exit(f"plot_spread: {path}: not a sweep CSV with columns {sorted(NEEDED)}")
        builds = collections.defaultdict(list)  # (scenario, claims, depots, order, teams) -> times
        bounds = {}
        for r in reader:
            key = (r["scenario"], r["claims"], int(r["depots"]), r["order"], int(r["teams"]))
            builds[key].append(int(r["makespan"]))
            bounds[key] = int(r["lower_bound"])
    return builds, bounds


def line(ax, builds, key_of, teams, label, style):
    points = [(t, builds[key_of(t)]) for t in teams if builds.get(key_of(t))]
    if not points:
        return
    xs = [t for t, _ in points]
    ax.plot(xs, [statistics.median(v) for _, v in points], style, label=label, markersize=3)
    ax.fill_between(xs, [min(v) for _, v in points], [max(v) for _, v in points], alpha=0.2)


def best(builds, scenario, claims, depots, order, teams):
    """The team count with the lowest median, and that median."""
    medians = [(statistics.median(builds[k]), t) for t in teams
               if (k := (scenario, claims, depots, order, t)) in builds]
    return min(medians) if medians else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--out", default=".", help="folder for the PNG files")
    args = parser.parse_args()
    builds, bounds = read(args.csv)
    scenarios = sorted({k[0] for k in builds})
    teams = sorted({k[4] for k in builds})
    depot_counts = sorted({k[2] for k in builds})
    claim_rules = sorted({k[1] for k in builds}, key=lambda c: c != "ready")
    seeds = len(next(iter(builds.values())))
    os.makedirs(args.out, exist_ok=True)
    for scenario in scenarios:
        fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
        for claims in claim_rules:
            for order, style in (("paper", "o-"), ("sorted", "s--")):
                line(left, builds, lambda t: (scenario, claims, 1, order, t), teams,
                     f"{order}, claims {claims}", style)
        line(left, {k: [v] for k, v in bounds.items()},
             lambda t: (scenario, "ready", 1, "paper", t), teams, "lower bound", "k:")
        left.set_title(f"{scenario}: one depot")
        for depots in depot_counts:
            for order, style in (("paper", "o-"), ("sorted", "s--")):
                line(right, builds, lambda t: (scenario, "ready", depots, order, t), teams,
                     f"{order}, {depots} depot{'s' if depots > 1 else ''}", style)
        right.set_title(f"{scenario}: claims ready, 1-{max(depot_counts)} depots")
        for ax in (left, right):
            ax.set_xlabel("teams")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
            ax.set_ylim(bottom=0)
        left.set_ylabel(f"build time (steps; median and range of {seeds} seeds)")
        fig.tight_layout()
        path = os.path.join(args.out, f"{scenario}.spread.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print(f"wrote {path}")

    print(f"\nBest build over {teams[0]}-{teams[-1]} teams (median of {seeds} seeds; team count; "
          "build / lower bound):\n")
    print("| scenario | claims | depots | paper | sorted |")
    print("| --- | --- | ---: | --- | --- |")
    for scenario in scenarios:
        for claims in claim_rules:
            for depots in depot_counts:
                cells = []
                for order in ("paper", "sorted"):
                    b = best(builds, scenario, claims, depots, order, teams)
                    bound = bounds[(scenario, claims, depots, order, b[1])]
                    cells.append(f"{b[0]:.0f} ({b[1]} teams; {b[0] / bound:.2f})")
                print(f"| {scenario} | {claims} | {depots} | {cells[0]} | {cells[1]} |")
    wide = [t for t in teams if t >= 6] or teams
    print(f"\nPaper / sorted, median over {wide[0]}-{wide[-1]} teams of the per-team medians:\n")
    print("| scenario | claims | " + " | ".join(f"{d} depot{'s' if d > 1 else ''}"
                                             for d in depot_counts) + " |")
    print("| --- | --- | " + " | ".join("---:" for _ in depot_counts) + " |")
    for scenario in scenarios:
        for claims in claim_rules:
            cells = []
            for depots in depot_counts:
                ratios = [statistics.median(builds[(scenario, claims, depots, "paper", t)]) /
                          statistics.median(builds[(scenario, claims, depots, "sorted", t)])
                          for t in wide]
                cells.append(f"{statistics.median(ratios):.2f}")
            print(f"| {scenario} | {claims} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
