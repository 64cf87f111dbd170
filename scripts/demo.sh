#!/usr/bin/env bash
# Sets up, builds, and deforms the bundled example (Spot tapered then twisted) into out/demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j2
mkdir -p out/demo
./build/cli/fcdeform deform testdata/anim/taper_twist.json testdata/meshes/spot.obj -o out/demo --overwrite
echo "frames are in $(pwd)/out/demo"
