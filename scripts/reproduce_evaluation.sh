#!/usr/bin/env bash
# Reproduces the paper's evaluation (§IV, Figs. 6-8): the three configurations, 1-16 teams, both
# orders; writes docs/evaluation.csv and the figures docs/figures/<scenario>.sweep.png.
#   bash scripts/reproduce_evaluation.sh [build-dir] [jobs]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
jobs=${2:-$(nproc)}
"$build/apps/voxplan" sweep examples/block_6x6x6.json examples/four_pillars_3x3x6.json \
  examples/nine_pillars_2x2x6.json --teams 1..16 --jobs "$jobs" --csv docs/evaluation.csv
/usr/bin/python3 scripts/plot_sweep.py docs/evaluation.csv --out docs/figures
