#!/usr/bin/env bash
# The `interop` test for lattices: Blender's Lattice modifier (B-Spline and Linear, several
# resolutions, points moved by keyed offsets and by factor curves) agrees with fcdeform's
# "bspline" and "linear" lattices to float32 rounding (see lattice_check.py), and a lattice's
# PC2, MDD and glb read back in Blender match its OBJ frames (blender_check.py). Exit 77
# (skipped) without Blender.
# usage: run_lattice_check.sh FCDEFORM TESTDATA_DIR LATTICE_CHECK_PY [BLENDER_CHECK_PY]
set -euo pipefail
fcdeform=$1 testdata=$2 script=$3
read_back_script=${4:-$(dirname "$script")/blender_check.py}
export PATH=/usr/bin:/bin
if ! command -v blender >/dev/null; then
  echo "SKIPPED: blender is not installed (bash scripts/setup.sh --interop installs it)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mesh=$testdata/meshes/${LATTICE_CHECK_MESH:-fuze.obj}
run() {  # SCRIPT LOG ARGS...: one Blender run; its blender_check lines, or its end when it failed
  local py=$1 log=$2 code
  shift 2
  set +e
  blender -b --factory-startup --python "$py" -- "$@" >"$log" 2>&1
  code=$?
  set -e
  grep "^blender_check" "$log" || true
  if [ "$code" -ne 0 ]; then
    echo "interop: Blender lattice check failed (exit $code); the end of Blender's output:"
    tail -40 "$log"
    exit 1
  fi
}
run "$script" "$work/write.log" write "$mesh" "$work"
for description in "$work"/*.json; do
  name=$(basename "$description" .json)
  mkdir "$work/$name"
  "$fcdeform" deform "$description" "$mesh" -o "$work/$name" --format obj --precision 9 \
    --frames 1-10
done
run "$script" "$work/check.log" check "$mesh" "$work"
grep -q "^blender_check: lattice" "$work/check.log"
# The lattice-deformed PC2, MDD and glb read back in Blender match the OBJ frames
# (blender_check.py, the general interop check): on test_sphere.obj, whose glb keeps its
# vertices one to one, with a description written for its box, and fuze.obj's glb with its UV
# seams in the check's `attributes` form. That form also compares Blender's re-derived normals
# (loosely): bspline_222 (keyed offsets only) keeps fuze unfolded; the stronger descriptions
# fold a few of fuze's small faces outside the box, where face-derived and analytic normals
# then disagree by nature.
sphere=$testdata/meshes/test_sphere.obj
read_back=$work/read_back
mkdir "$read_back" "$read_back/descriptions"
run "$script" "$work/write_sphere.log" write "$sphere" "$read_back/descriptions"
for format in obj pc2 mdd glb; do
  "$fcdeform" deform "$read_back/descriptions/bspline_337.json" "$sphere" -o "$read_back" \
    --format "$format" --frames 1-10
done
run "$read_back_script" "$work/read_back.log" "$sphere" "$read_back/test_sphere.pc2" \
  "$read_back/test_sphere.mdd" "$read_back/test_sphere.glb" "$read_back/test_sphere.{frame}.obj" \
  1 24 1 4 10
for format in obj glb; do
  "$fcdeform" deform "$work/bspline_222.json" "$mesh" -o "$read_back" --format "$format" --frames 1-10
done
stem=$(basename "$mesh" .obj)
run "$read_back_script" "$work/attributes.log" attributes "$mesh" "$read_back/$stem.glb" \
  "$read_back/$stem.{frame}.obj" 24 1 4 10
