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
  case "$name" in robot_model*) continue ;; esac  # robot models, not scenarios
  "$build/apps/voxplan" order "$scenario" --dot "$tmp/$name.dot" --slice-dot "$tmp/$name.slices.dot" > /dev/null
  dot -Tsvg "$tmp/$name.dot" -o "docs/figures/$name.gc.svg"
  dot -Tsvg "$tmp/$name.slices.dot" -o "docs/figures/$name.slices.svg"
done
echo "wrote docs/figures/*.svg"

# Frames of real builds, drawn by the viewer (docs/viewer.md): the paper's block with four teams,
# and the Stanford bunny (2,782 voxels) with eight, each half built.
"$build/apps/voxplan" plan examples/block_6x6x6.json --teams 4 --no-baseline --quiet \
  --html "$tmp/block.html" > /dev/null
node scripts/viewer_picture.mjs "$tmp/block.html" docs/figures/viewer_block_6x6x6.png --at 0.5 --colour team \
  --size 1100x760 --page docs/figures/viewer_page_block_6x6x6.png
bunny="$build/tests/data/cgal/bunny00.off"
if [ -f "$bunny" ]; then
  "$build/apps/voxplan" plan "$bunny" --resolution 24 --rotate 90,0,0 --keep grounded --teams 8 \
    --no-baseline --quiet --html "$tmp/bunny.html" > /dev/null
  node scripts/viewer_picture.mjs "$tmp/bunny.html" docs/figures/viewer_bunny.png --at 0.55 --colour step --size 1100x760
fi
echo "wrote docs/figures/viewer_*.png"
