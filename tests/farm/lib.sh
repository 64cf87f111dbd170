# Shared set-up for the farm tests: $FCD (the binary), $DATA (testdata), a scratch dir $T.
set -euo pipefail
FCD="$1"
DATA="$2"
T="$(mktemp -d "${TMPDIR:-/tmp}/fcd-farm.XXXXXX")"
trap 'rm -rf "$T"' EXIT
ANIM="$DATA/anim/taper_twist.json"
MESH="$DATA/meshes/spot.obj"
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
# No temporaries left in a folder.
no_temporaries() { ! ls -A "$1" | grep -q '\.tmp-' || fail "temporaries left in $1: $(ls -A "$1" | grep '\.tmp-')"; }
