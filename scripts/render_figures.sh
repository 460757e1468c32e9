#!/usr/bin/env bash
# Renders the figures of docs/ with the tools themselves: for every example scenario, the DOT of G_C
# and of the slice graph written by `voxplan order`, drawn by GraphViz into docs/figures/*.svg.
#   bash scripts/render_figures.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
mkdir -p docs/figures
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for scenario in examples/*.json; do
  name=$(basename "$scenario" .json)
  "$build/apps/voxplan" order "$scenario" --dot "$tmp/$name.dot" --slice-dot "$tmp/$name.slices.dot" > /dev/null
  dot -Tsvg "$tmp/$name.dot" -o "docs/figures/$name.gc.svg"
  dot -Tsvg "$tmp/$name.slices.dot" -o "docs/figures/$name.slices.svg"
done
echo "wrote docs/figures/*.svg"
