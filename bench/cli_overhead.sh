#!/usr/bin/env bash
# What the CLI adds on top of the library: times `voxplan order` on solid blocks of 10^4, 10^5 and
# 10^6 voxels (scenario files generated here) and prints the CLI's own phase times beside the total.
#   bash bench/cli_overhead.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for dims in "25 20 20" "50 50 40" "100 100 100"; do
  set -- $dims
  file="$tmp/block_$1x$2x$3.json"
  awk -v sx="$1" -v sy="$2" -v sz="$3" 'BEGIN {
    printf "{\"voxels\": ["; sep = ""
    for (z = 1; z <= sz; z++) for (y = 0; y < sy; y++) for (x = 0; x < sx; x++) { printf "%s[%d,%d,%d]", sep, x, y, z; sep = "," }
    print "]}" }' > "$file"
  start=$(date +%s.%N)
  "$build/apps/voxplan" order "$file" --json "$tmp/out.json" > "$tmp/summary.txt"
  end=$(date +%s.%N)
  echo "== $1x$2x$3 ($(( $1 * $2 * $3 )) voxels), $(du -h "$file" | cut -f1) scenario, $(du -h "$tmp/out.json" | cut -f1) order JSON"
  grep -E "^time" "$tmp/summary.txt"
  awk -v s="$start" -v e="$end" 'BEGIN { printf "total wall time of voxplan order --json: %.1f ms\n", (e - s) * 1000 }'
done
