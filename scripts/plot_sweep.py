#!/usr/bin/python3
"""Turns `voxplan sweep` CSVs into the paper's figures (Figs. 6-8): build time against the number
of teams, one line per order, plus the paper's baseline and our lower bound, one PNG per scenario.

    python3 scripts/plot_sweep.py sweep.csv [more.csv ...] --out docs/figures

Several CSVs (shards of one sweep) are read as one. Needs Debian's python3-matplotlib.
"""
import argparse
import collections
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(paths):
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            needed = {"scenario", "order", "teams", "makespan", "baseline", "lower_bound"}
            if not reader.fieldnames or not needed <= set(reader.fieldnames):
                sys.exit(f"plot_sweep: {path}: not a voxplan sweep CSV (columns {sorted(needed)})")
            rows.extend(reader)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--out", default=".", help="folder for the PNG files")
    args = parser.parse_args()
    rows = read_rows(args.csv)
    os.makedirs(args.out, exist_ok=True)
    by_scenario = collections.defaultdict(list)
    for r in rows:
        by_scenario[r["scenario"]].append(r)
    for scenario, rs in sorted(by_scenario.items()):
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        baseline, bound = {}, {}
        for order, style in (("paper", "o-"), ("sorted", "s-")):
            points = sorted((int(r["teams"]), int(r["makespan"])) for r in rs if r["order"] == order)
            if points:
                label = "our order (G_C)" if order == "paper" else "sorted order (z, y, x)"
                ax.plot(*zip(*points), style, label=label, markersize=4)
        for r in rs:
            if r["baseline"]:
                baseline[int(r["teams"])] = float(r["baseline"])
            bound[int(r["teams"])] = int(r["lower_bound"])
        if baseline:
            ax.plot(*zip(*sorted(baseline.items())), "k--", label="baseline (sorted, 1 team / teams)")
        ax.plot(*zip(*sorted(bound.items())), ":", color="grey", label="lower bound")
        ax.set_xlabel("teams")
        ax.set_ylabel("build time (steps)")
        ax.set_title(scenario)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        path = os.path.join(args.out, f"{scenario}.sweep.png")
        fig.savefig(path, dpi=120)
        plt.close(fig)
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
