#!/usr/bin/env bash
# Builds the command-line tools and cuts a cylindrical through-hole into a small hex plate:
#   examples/data/plate.vtk (12x12x6 hexes on [0,1]x[0,1]x[0,0.5]) minus
#   examples/data/cylinder.stl (r = 0.2, axis z through (0.5, 0.5), z in [-0.1, 0.6]).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/common.sh

if [ ! -f examples/hexcut.cc ] || [ ! -f examples/hexcut_info.cc ]; then
  echo "demo.sh: examples/hexcut.cc / examples/hexcut_info.cc are not there yet" >&2
  exit 1
fi
hexcut_deps
hexcut_configure
hexcut_build --target hexcut-cli hexcut-info

B=$HEXCUT_BUILD_DIR
"$B/examples/hexcut" examples/data/plate.vtk examples/data/cylinder.stl \
  -o "$B/demo_out.vtk" --report "$B/demo_report.json"
"$B/examples/hexcut-info" "$B/demo_out.vtk"
echo "--- $B/demo_report.json"
cat "$B/demo_report.json"
echo
echo "Result mesh: $B/demo_out.vtk (open it in ParaView)"
