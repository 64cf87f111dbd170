#!/usr/bin/env bash
# GNU parallel runs 4 chunks at once into one folder; one of them is killed halfway and rerun
# with --resume. The folder must equal, byte for byte, one clean run over the whole range.
source "$(dirname "$0")/lib.sh"
command -v parallel >/dev/null || skip "GNU parallel is not installed"
need xxhsum
RANGE=1-800
mkdir "$T/whole" "$T/chunks"
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/whole" --frames $RANGE --threads 2
parallel --halt now,fail=1 "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames $RANGE \
  --chunk {}/4 --threads 1 ::: 1 2 3 4
diff -r "$T/whole" "$T/chunks" || fail "4 parallel chunks differ from one whole run"

# Kill chunk 3 halfway (SIGKILL: no chance to clean up), then resume it.
rm -rf "$T/chunks" && mkdir "$T/chunks"
parallel "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames $RANGE --chunk {}/4 --threads 1 ::: 1 2 4
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames $RANGE --chunk 3/4 --threads 1 &
pid=$!
# Chunk 3 of 4 writes frames 401-600: stop it once it has written some, then SIGKILL it.
in_chunk3() { ls "$T/chunks" | awk -F. '/^spot\.[0-9]+\.obj$/ && $2+0 > 400 && $2+0 <= 600' | wc -l; }
for _ in $(seq 400); do
  [ "$(in_chunk3)" -ge 10 ] && break
  sleep 0.02
done
kill -STOP $pid
kill -9 $pid; wait $pid 2>/dev/null || true
[ "$(in_chunk3)" -lt 200 ] || fail "the killed chunk finished before it was killed; make it slower"
# Every frame file present is whole (it opens and has all vertices).
for f in "$T"/chunks/spot.*.obj; do
  cmp -s "$f" "$T/whole/$(basename "$f")" || fail "$(basename "$f") is not whole after SIGKILL"
done
# The resume writes only what is missing: the whole frames keep their inode.
whole_frames "$T/chunks" "$T/whole" >"$T/whole.list"
inodes_of "$T/chunks" "$T/whole.list" >"$T/inodes.before"
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames $RANGE --chunk 3/4 --resume
inodes_of "$T/chunks" "$T/whole.list" >"$T/inodes.after"
cmp -s "$T/inodes.before" "$T/inodes.after" ||
  fail "--resume of the killed chunk rewrote frames that were whole ($(diff "$T/inodes.before" "$T/inodes.after" | grep -c '^>') changed inode)"
no_temporaries "$T/chunks"
no_journal "$T/chunks"
diff -r "$T/whole" "$T/chunks" || fail "folder after kill + resume differs from one whole run"
"$FCD" compare "$T/whole" "$T/chunks" >/dev/null || fail "compare says the folders differ"

# One vertex moved by more than the tolerance: exit 1, naming the frame and the vertex.
f="$T/chunks/spot.0123.obj"
awk 'BEGIN{n=0} /^v /{n++; if(n==17){$2=$2+0.5}} {print}' "$f" > "$T/moved" && mv "$T/moved" "$f"
set +e
out=$("$FCD" compare "$T/whole" "$T/chunks" --tolerance 1e-3)
rc=$?
set -e
[ $rc -eq 1 ] || fail "compare exited $rc for a moved vertex, not 1"
echo "$out" | grep -q "first over tolerance: spot.0123.obj, vertex 16" || fail "compare did not name frame and vertex: $out"
echo "4 chunks in parallel, kill + resume: identical to one run; moved vertex found"
