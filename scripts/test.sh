#!/usr/bin/env bash
# Sets up, builds with warnings as errors, and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --interop
cmake --preset ci >/dev/null
# The Khronos glTF validator, from the npm registry; its test is skipped when this fails.
validator=build-ci/tools/node_modules/gltf-validator
if [ ! -d "$validator" ] && command -v npm >/dev/null; then
  mkdir -p build-ci/tools
  (cd build-ci/tools && npm install --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10) ||
    echo "test: could not install gltf-validator from npm; the glb validation test will be skipped" >&2
fi
cmake --build --preset ci
ctest --preset ci --timeout 600
