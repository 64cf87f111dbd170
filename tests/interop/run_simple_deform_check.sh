#!/usr/bin/env bash
# The `interop_simple_deform` test: fcdeform's description version 2 reproduces Blender's Simple
# Deform modifier with an origin object (Twist, Taper and Bend about X, Y and Z, moved and
# rotated origins in every Euler order, limits, locks, keyframed angles, stacks of two) on
# spot.obj, fuze.obj and test_sphere.obj, to
# float32 rounding (simple_deform_check.py's TOLERANCE times the mesh's size), and Blender reads
# one such job's PC2, MDD and glb back (blender_check.py). Exit 77 (skipped) without Blender.
# usage: run_simple_deform_check.sh FCDEFORM TESTDATA_DIR SIMPLE_DEFORM_CHECK_PY
set -euo pipefail
fcdeform=$1 testdata=$2 script=$3
blender_check=$(dirname "$script")/blender_check.py
# A clean PATH, so that a Blender from elsewhere (or a python without NumPy) cannot stand in.
export PATH=/usr/bin:/bin
if ! command -v blender >/dev/null; then
  echo "SKIPPED: blender is not installed (bash scripts/setup.sh --interop installs it)"
  exit 77
fi
# FCD_KEEP_WORK=1 keeps the cases, descriptions and outputs for a look afterwards.
work=$(mktemp -d)
if [ "${FCD_KEEP_WORK:-}" = 1 ]; then
  echo "simple_deform: working in $work (kept)"
else
  trap 'rm -rf "$work"' EXIT
fi
mkdir "$work/blender" "$work/fcdeform"
status=0

# LOG ARGS...: one Blender run; exits the test with Blender's output when it fails.
blender_run() {
  local log=$1 code
  shift
  set +e
  blender -b --factory-startup --python "$@" >"$log" 2>&1
  code=$?
  set -e
  if [ "$code" -ne 0 ]; then
    echo "simple_deform: Blender failed (exit $code); the end of its output:"
    tail -40 "$log"
    exit 1
  fi
}

# 1. Blender: every case's evaluated positions and the version-2 description that maps it.
blender_run "$work/blender.log" "$script" -- blender "$work/blender" \
  "$testdata/meshes/spot.obj" "$testdata/meshes/fuze.obj" "$testdata/meshes/test_sphere.obj"
grep "^simple_deform_check" "$work/blender.log"

# 2. The mapping against an independent numpy implementation of the version-2 formulas.
python3 "$script" reference "$work/blender" || status=1

# 3. fcdeform on every description, compared with Blender vertex by vertex, frame by frame.
python3 - "$work/blender/cases.json" >"$work/cases.txt" <<'EOF'
import json, sys
for c in json.load(open(sys.argv[1])):
    if "not_expressible" not in c:
        print(c["name"], c["mesh"])
EOF
while read -r name mesh; do
  mkdir "$work/fcdeform/$name"
  if ! "$fcdeform" deform "$work/blender/$name.json" "$mesh" -o "$work/fcdeform/$name" \
      --format obj --precision 9 --normals none >"$work/fcdeform/$name.log" 2>&1; then
    echo "fcdeform: $name: deform failed: $(tail -3 "$work/fcdeform/$name.log" | tr '\n' ' ')"
    rmdir "$work/fcdeform/$name" 2>/dev/null || true
  fi
done <"$work/cases.txt"
python3 "$script" compare "$work/blender" "$work/fcdeform" || status=1

# 4. A version-2 job (a stack of two, each with its own origin) read back by Blender with
#    blender_check.py: the sphere's PC2, MDD and glb against its OBJ frames. (Its glb has one
#    vertex per OBJ vertex, which that form needs: spot's and fuze's UV seams split theirs; and
#    blender_check's `attributes` form, for fuze, compares Blender's re-derived normals, which
#    part from fcdeform's by more than its tolerance under bends and twists this strong.)
readback() {  # LABEL BLENDER_CHECK_ARGS...
  local label=$1 code
  shift
  set +e
  blender -b --factory-startup --python "$blender_check" -- "$@" >"$work/$label.log" 2>&1
  code=$?
  set -e
  sed -n "s/^blender_check: /readback $label: /p" "$work/$label.log"
  if [ "$code" -ne 0 ] || ! grep -q "^blender_check: " "$work/$label.log"; then
    echo "readback $label: FAIL (Blender exit $code); the end of its output:"
    tail -20 "$work/$label.log"
    status=1
  fi
}
write() {  # CASE MESH DIR FORMAT...: fcdeform's default precision and normals, as a user's job
  local case=$1 mesh=$2 dir=$3 format
  shift 3
  mkdir -p "$dir"
  for format in "$@"; do
    if ! "$fcdeform" deform "$work/blender/$case.json" "$mesh" -o "$dir" --format "$format" \
        >>"$dir.log" 2>&1; then
      echo "readback $case: FAIL: fcdeform could not write $format: $(tail -3 "$dir.log" | tr '\n' ' ')"
      status=1
      return 1
    fi
  done
}
sphere=$testdata/meshes/test_sphere.obj
if write test_sphere_stack_taper_twist "$sphere" "$work/rb_sphere" obj pc2 mdd glb; then
  readback test_sphere_stack_taper_twist "$sphere" "$work/rb_sphere/test_sphere.pc2" \
    "$work/rb_sphere/test_sphere.mdd" "$work/rb_sphere/test_sphere.glb" \
    "$work/rb_sphere/test_sphere.{frame}.obj" 1 24 1 3 5
fi

if [ "$status" -eq 0 ]; then
  echo "simple_deform: every case agrees with Blender"
else
  echo "simple_deform: FAILED"
fi
exit "$status"
