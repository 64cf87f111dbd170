#!/usr/bin/env bash
# The `interop` test: Blender, headless, plays fcdeform's PC2, MDD and glb on the rest mesh and
# agrees with fcdeform's OBJ output (see blender_check.py). Exit 77 (skipped) without Blender.
# usage: run_blender_check.sh FCDEFORM TESTDATA_DIR BLENDER_CHECK_PY
set -euo pipefail
fcdeform=$1 testdata=$2 script=$3
# A clean PATH, so that a Blender from elsewhere (or a python on PATH) cannot stand in.
export PATH=/usr/bin:/bin
if ! command -v blender >/dev/null; then
  echo "SKIPPED: blender is not installed (bash scripts/setup.sh --interop installs it)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
anim=$testdata/anim/taper_twist.json
mesh=$testdata/meshes/test_sphere.obj
for format in obj pc2 mdd glb; do
  "$fcdeform" deform "$anim" "$mesh" -o "$work" --format "$format"
done
set +e
blender -b --factory-startup --python "$script" -- "$mesh" "$work/test_sphere.pc2" \
  "$work/test_sphere.mdd" "$work/test_sphere.glb" "$work/test_sphere.{frame}.obj" 1 24 1 24 48 \
  >"$work/blender.log" 2>&1
code=$?
set -e
grep "^blender_check" "$work/blender.log" || true
if [ "$code" -ne 0 ] || ! grep -q "^blender_check: frame" "$work/blender.log"; then
  echo "interop: Blender check failed (exit $code); the end of Blender's output:"
  tail -40 "$work/blender.log"
  exit 1
fi
