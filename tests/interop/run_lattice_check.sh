#!/usr/bin/env bash
# The `interop` test for lattices: Blender's Lattice modifier (B-Spline and Linear, several
# resolutions, points moved by keyed offsets and by factor curves) agrees with fcdeform's
# "bspline" and "linear" lattices to float32 rounding (see lattice_check.py). Exit 77 (skipped)
# without Blender.
# usage: run_lattice_check.sh FCDEFORM TESTDATA_DIR LATTICE_CHECK_PY
set -euo pipefail
fcdeform=$1 testdata=$2 script=$3
export PATH=/usr/bin:/bin
if ! command -v blender >/dev/null; then
  echo "SKIPPED: blender is not installed (bash scripts/setup.sh --interop installs it)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mesh=$testdata/meshes/${LATTICE_CHECK_MESH:-fuze.obj}
run() {  # LOG ARGS...: one Blender run; its blender_check lines, or its end when it failed
  local log=$1 code
  shift
  set +e
  blender -b --factory-startup --python "$script" -- "$@" >"$log" 2>&1
  code=$?
  set -e
  grep "^blender_check" "$log" || true
  if [ "$code" -ne 0 ]; then
    echo "interop: Blender lattice check failed (exit $code); the end of Blender's output:"
    tail -40 "$log"
    exit 1
  fi
}
run "$work/write.log" write "$mesh" "$work"
for description in "$work"/*.json; do
  name=$(basename "$description" .json)
  mkdir "$work/$name"
  "$fcdeform" deform "$description" "$mesh" -o "$work/$name" --format obj --precision 9 \
    --frames 1-10
done
run "$work/check.log" check "$mesh" "$work"
grep -q "^blender_check: lattice" "$work/check.log"
