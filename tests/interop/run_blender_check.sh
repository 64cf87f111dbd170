#!/usr/bin/env bash
# The `interop` test: Blender, headless, plays fcdeform's PC2, MDD and glb on the rest mesh and
# agrees with fcdeform's OBJ output, and opens a glb of a mesh with UV seams and normals
# (fuze.obj) with its UV map and normals (see blender_check.py), and plays a PC2 of subframes
# (blender_subframes.py). Exit 77 (skipped) without
# Blender.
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
fuze=$testdata/meshes/fuze.obj
for format in obj glb; do
  "$fcdeform" deform "$anim" "$fuze" -o "$work" --format "$format" --frames 1-48
done
run() {  # LOG ARGS...: one Blender run; its blender_check lines, or its end when it failed
  local log=$1 code
  shift
  set +e
  blender -b --factory-startup --python "${py:-$script}" -- "$@" >"$log" 2>&1
  code=$?
  set -e
  grep "^blender_check" "$log" || true
  if [ "$code" -ne 0 ] || ! grep -q "^blender_check: " "$log"; then
    echo "interop: Blender check failed (exit $code); the end of Blender's output:"
    tail -40 "$log"
    exit 1
  fi
}
run "$work/blender.log" "$mesh" "$work/test_sphere.pc2" "$work/test_sphere.mdd" \
  "$work/test_sphere.glb" "$work/test_sphere.{frame}.obj" 1 24 1 24 48
run "$work/attributes.log" attributes "$fuze" "$work/fuze.glb" "$work/fuze.{frame}.obj" 24 1 24 48
# Subframes (issue 14): a PC2 of 1-12x0.25 that Blender's Mesh Cache plays at subframes, from its
# header's startFrame and sampleRate, matches the OBJs of the same subframes.
sub=$work/subframes
mkdir -p "$sub"
for format in obj pc2; do
  "$fcdeform" deform "$anim" "$mesh" -o "$sub" --format "$format" --frames 1-12x0.25
done
py=$(dirname "$script")/blender_subframes.py run "$work/subframes.log" "$mesh" \
  "$sub/test_sphere.pc2" "$sub" test_sphere 1 1.25 1.5 1.75 2 6.75 11.5 11.75 12
