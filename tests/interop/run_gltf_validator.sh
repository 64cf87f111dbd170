#!/usr/bin/env bash
# The glb fcdeform writes passes the Khronos glTF validator (npm's gltf-validator, installed by
# scripts/test.sh into build-ci/tools). Exit 77 (skipped) when node or the validator is absent.
# usage: run_gltf_validator.sh FCDEFORM TESTDATA_DIR VALIDATOR_DIR VALIDATE_GLB_JS
set -euo pipefail
fcdeform=$1 testdata=$2 validator=$3 script=$4
if ! command -v node >/dev/null || [ ! -f "$validator/package.json" ]; then
  echo "SKIPPED: node or gltf-validator is missing (scripts/test.sh installs it into $validator)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A triangle mesh with vertex normals, one of quads and polygons (split into fans by the
# writer), one with UV seams and normals (split into glTF vertices), one with UVs and normals
# recomputed per frame (zero rest slots), and one without normals.
"$fcdeform" deform "$testdata/anim/taper_twist.json" "$testdata/meshes/test_sphere.obj" -o "$work" \
  --format glb
"$fcdeform" deform "$testdata/anim/taper.json" "$testdata/meshes/cube.obj" -o "$work" --format glb \
  --frames 1-5
"$fcdeform" deform "$testdata/anim/taper_twist.json" "$testdata/meshes/fuze.obj" -o "$work" \
  --format glb --frames 1-48x4
mkdir "$work/none"
"$fcdeform" deform "$testdata/anim/wave.json" "$testdata/meshes/spot.obj" -o "$work" --format glb \
  --frames 1-8 --normals recompute
"$fcdeform" deform "$testdata/anim/wave.json" "$testdata/meshes/spot.obj" -o "$work/none" \
  --format glb --frames 1-8 --normals none
node "$script" "$validator" "$work/test_sphere.glb" "$work/cube.glb" "$work/fuze.glb" \
  "$work/spot.glb" "$work/none/spot.glb"
