#!/usr/bin/env bash
# Proves a refactoring left the builds alone: reruns the paper's evaluation sweep (96 builds) and the
# terrain comparison (288 builds) with BUILD_DIR's voxplan and diffs every build time and baseline
# against the committed docs/evaluation.csv and docs/terrain.csv (the scenario, order, teams,
# makespan and baseline columns: bounds and planning seconds aside).
#   bash scripts/check_build_times_unchanged.sh [build-dir]
# Exit 0 and "unchanged" when both diffs are empty; the diff and exit 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/apps/voxplan" sweep examples/block_6x6x6.json examples/four_pillars_3x3x6.json \
  examples/nine_pillars_2x2x6.json --teams 1..16 --jobs "$(nproc)" --csv "$work/evaluation.csv" >/dev/null
/usr/bin/python3 scripts/compare_orders_on_terrain.py --voxplan "$build/apps/voxplan" \
  --jobs "$(nproc)" --csv "$work/terrain.csv" --plot "" >/dev/null
status=0
for name in evaluation terrain; do
  if diff <(cut -d, -f1-5 "docs/$name.csv") <(cut -d, -f1-5 "$work/$name.csv"); then
    echo "$name: $(($(wc -l <"docs/$name.csv") - 1)) builds unchanged"
  else
    echo "$name: build times changed (diff above)"
    status=1
  fi
done
exit $status
