#!/usr/bin/env bash
# Sets up, builds with warnings as errors, and runs the whole test suite; then makes the .deb
# from that build and installs and tries it (tests/package/install_deb.sh); then the same suite
# under AddressSanitizer + UndefinedBehaviorSanitizer, then each fuzz target for a bounded time
# (FCD_FUZZ_SECONDS, 30 s by default) on its seed corpus. See docs/robustness.md.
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
cmake --build --preset ci -j2
ctest --preset ci --timeout 600
# The .deb from that build, installed with apt-get and used as a farm would (skipped, 77, where
# not root or without apt).
status=0
bash tests/package/install_deb.sh build-ci || status=$?
if [ "$status" -eq 77 ]; then
  echo "test: the package test was skipped" >&2
elif [ "$status" -ne 0 ]; then
  exit "$status"
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cmake --preset asan-ubsan >/dev/null
cmake --build --preset asan-ubsan -j2
ctest --preset asan-ubsan -LE 'interop|fuzz|slurm' --timeout 900

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j2
ctest --preset fuzz -L fuzz -j2
