#!/usr/bin/python3
"""Relays by choice against builds without (docs/results.md, "Relays by choice"): from two
`voxplan sweep` CSVs of the paper's configurations over several seeds — one with `--relay-moves`,
one without (rows with other depot counts or claim rules are left out) — one PNG with a panel per
configuration, each line the median over the seeds with the range shaded, and the Markdown table of
the medians at some team counts, their ratios, the best builds and the sums.

    /usr/bin/python3 scripts/plot_relays.py docs/evaluation_spread.csv docs/relays.csv \\
        --out docs/figures/relays.png

Needs Debian's python3-matplotlib.
"""
import argparse
import collections
import csv
import statistics
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

NEEDED = {"scenario", "order", "teams", "makespan", "depots", "seed", "claims"}
NAMES = {"block_6x6x6": "block", "four_pillars_3x3x6": "four pillars",
         "nine_pillars_2x2x6": "nine pillars"}
SHOWN_TEAMS = (1, 2, 4, 8, 12, 16)


def read(path):
    """{(scenario, order, teams): [build per seed]} of the one-depot rows with claims ready."""
    builds = collections.defaultdict(list)
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if not reader.fieldnames or not NEEDED <= set(reader.fieldnames):
            sys.exit(f"{path}: not a voxplan sweep CSV with columns {sorted(NEEDED)}")
        for row in reader:
            if row["depots"] == "1" and row["claims"] == "ready":
                builds[(row["scenario"], row["order"], int(row["teams"]))].append(
                    int(row["makespan"]))
    if not builds:
        sys.exit(f"{path}: no one-depot builds with claims ready")
    return builds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("without", help="sweep CSV without relays")
    parser.add_argument("relays", help="sweep CSV with --relay-moves")
    parser.add_argument("--out", default="docs/figures/relays.png")
    args = parser.parse_args()
    without, relays = read(args.without), read(args.relays)
    median = {k: statistics.median(v) for k, v in without.items()}
    median_r = {k: statistics.median(v) for k, v in relays.items()}
    scenarios = [s for s in NAMES if any(k[0] == s for k in median_r)]
    if not scenarios or not set(median_r) <= set(median):
        sys.exit("the two CSVs must hold the same configurations, orders and team counts")

    print("| configuration | order | " + " | ".join(str(t) for t in SHOWN_TEAMS) +
          " | best (teams 1–16) | sum of the medians |")
    print("| --- | --- | " + " | ".join("---:" for _ in SHOWN_TEAMS) + " | --- | --- |")
    for s in scenarios:
        for order in ("paper", "sorted"):
            keys = sorted(k for k in median_r if k[:2] == (s, order))
            cells = []
            for t in SHOWN_TEAMS:
                if (s, order, t) in median_r:
                    with_, without_ = median_r[(s, order, t)], median[(s, order, t)]
                    cells.append(f"{with_:,.0f} ({with_ / without_:.2f})")
            best, best_r = min(median[k] for k in keys), min(median_r[k] for k in keys)
            total, total_r = sum(median[k] for k in keys), sum(median_r[k] for k in keys)
            print(f"| {NAMES[s]} | {order} | " + " | ".join(cells) +
                  f" | {best:,.0f} → {best_r:,.0f} | {total:,.0f} → {total_r:,.0f} "
                  f"({(total_r / total - 1) * 100:+.1f} %) |")

    fig, axes = plt.subplots(1, len(scenarios), figsize=(5 * len(scenarios), 4), sharey=False)
    for ax, s in zip(axes if len(scenarios) > 1 else [axes], scenarios):
        for order, colour in (("paper", "tab:blue"), ("sorted", "tab:orange")):
            for data, style, label in ((without, "--", "without"),
                                       (relays, "-", "--relay-moves 8")):
                teams = sorted(k[2] for k in data if k[:2] == (s, order))
                runs = [data[(s, order, t)] for t in teams]
                ax.plot(teams, [statistics.median(r) for r in runs], style, color=colour,
                        label=f"{order}, {label}")
                ax.fill_between(teams, [min(r) for r in runs], [max(r) for r in runs],
                                color=colour, alpha=0.12)
        ax.set_title(f"{NAMES[s]}, one depot")
        ax.set_xlabel("teams")
        ax.set_ylabel("build time (steps; median, range of the seeds)")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
