#!/usr/bin/env bash
# Installs everything voxplan needs to build, test and render its figures on Debian 12 (run as root).
# Debian packages only; nothing is downloaded from anywhere else.
set -euo pipefail
packages=(
  g++ cmake ninja-build ccache       # toolchain
  clang libclang-rt-14-dev           # clang 14 and libFuzzer: the fuzz harnesses (fuzz/, scripts/fuzz.sh)
  libboost-graph-dev                 # Boost.Graph: slice graph, G_C, GraphViz output
  nlohmann-json3-dev                 # scenario / order JSON
  libcgal-dev libgmp-dev libmpfr-dev # CGAL: mesh reading, validation, exact voxelisation
  libeigen3-dev                      # affine transforms of meshes
  libcgal-demo                       # CGAL's sample meshes (real data for the mesh tests)
  python3 python3-matplotlib         # scripts/plot_sweep.py: the evaluation's figures
  libopenvdb-dev                     # OpenVDB: the comparison in bench/ (built only when found)
  libgtest-dev                       # GoogleTest (tests/)
  libcli11-dev                       # CLI11: the voxplan command line
  graphviz                           # `dot -Tsvg` renders the DOT files the CLI writes
  chromium                           # the viewer's browser test (tests/viewer, headless)
  pybind11-dev python3-dev           # the Python module (bindings/python)
  python3-numpy python3-pytest       # its arrays and its tests, under Debian's /usr/bin/python3
  freecad-python3                    # FreeCAD 0.20: the macro's test in a real CAD program (freecadcmd)
)
# Node.js and npm build the viewer page (viewer/, with esbuild and three.js from the npm registry).
# A machine may have them from elsewhere (nodesource's nodejs carries its own npm): only a
# missing command is installed from Debian.
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The viewer's packages, exactly as package-lock.json pins them, when they are not there yet.
viewer="$(dirname "$0")/../viewer"
if [ ! -f "$viewer/node_modules/.package-lock.json" ] ||
   [ "$viewer/package-lock.json" -nt "$viewer/node_modules/.package-lock.json" ]; then
  (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error)
fi
