#!/usr/bin/env bash
# Proves a change left the builds alone: runs the paper's evaluation sweep (96 builds) and the
# terrain comparison (288 builds) with BUILD_DIR's voxplan and diffs every build time and baseline
# (the scenario, order, teams, makespan and baseline columns: bounds and planning seconds aside)
# against REFERENCE: another voxplan binary (say, one built before the change, copied aside), run
# the same way, or, without it, the committed docs/evaluation.csv and docs/terrain.csv — which hold
# the builds of the planner they were measured with (docs/results.md says which), so only a binary
# gives a before-and-after comparison of today's code.
#   bash scripts/check_build_times_unchanged.sh [build-dir] [reference-voxplan]
# Exit 0 and "unchanged" when both diffs are empty; the diff and exit 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
reference=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sweep() {  # sweep VOXPLAN DIR
  mkdir -p "$2"
  "$1" sweep examples/block_6x6x6.json examples/four_pillars_3x3x6.json \
    examples/nine_pillars_2x2x6.json --teams 1..16 --jobs "$(nproc)" --csv "$2/evaluation.csv" >/dev/null
  /usr/bin/python3 scripts/compare_orders_on_terrain.py --voxplan "$1" \
    --jobs "$(nproc)" --csv "$2/terrain.csv" --plot "" >/dev/null
}
sweep "$build/apps/voxplan" "$work/new"
if [ -n "$reference" ]; then
  sweep "$reference" "$work/reference"
  against="$work/reference"
else
  against=docs
fi
status=0
for name in evaluation terrain; do
  if diff <(cut -d, -f1-5 "$against/$name.csv") <(cut -d, -f1-5 "$work/new/$name.csv"); then
    echo "$name: $(($(wc -l <"$against/$name.csv") - 1)) builds unchanged"
  else
    echo "$name: build times changed (diff above)"
    status=1
  fi
done
exit $status
