#!/usr/bin/env bash
# GNU parallel runs 4 chunks at once into one folder; then again with one of them killed at a
# random moment and rerun with --resume. The folder must equal, byte for byte, one clean run over the whole range.
source "$(dirname "$0")/lib.sh"
command -v parallel >/dev/null || skip "GNU parallel is not installed"
need xxhsum
RANGE=1-800
mkdir "$T/whole" "$T/chunks"
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/whole" --frames $RANGE --threads 2
parallel --halt now,fail=1 "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames $RANGE \
  --chunk {}/4 --threads 1 ::: 1 2 3 4
diff -r "$T/whole" "$T/chunks" || fail "4 parallel chunks differ from one whole run"

# All four under GNU parallel again; one chunk, picked at random, is SIGKILLed at a random
# moment (after a random number of its 200 frames: stopped first, so that it cannot finish
# between the count and the kill), then run again with --resume. A chunk takes about 0.1 s, so
# the count is polled without forking, and a try in which the victim won the race is repeated.
mkfifo "$T/tick" && exec {tick}<>"$T/tick"  # read -t on it: a sleep without a fork
victim=$((RANDOM % 4 + 1))
victim_files=()
for ((f = (victim - 1) * 200 + 1; f <= victim * 200; f++)); do
  victim_files+=("$T/chunks/$(printf 'spot.%04d.obj' $f)")
done
count_victim() { VN=0; local f; for f in "${victim_files[@]}"; do [ -e "$f" ] && VN=$((VN + 1)); done; return 0; }
for try in 1 2 3 4 5 6; do
  rm -rf "$T/chunks" "$T"/pid.* && mkdir "$T/chunks"
  target=$((RANDOM % (120 / try) + 1))
  parallel "echo \$\$ > $T/pid.{}; exec $FCD -q deform $ANIM $MESH -o $T/chunks --frames $RANGE --chunk {}/4 --threads 1" \
    ::: 1 2 3 4 &
  par=$!
  VN=0
  for _ in $(seq 4000); do
    if [ -s "$T/pid.$victim" ]; then
      count_victim
      [ $VN -ge $target ] && break
    fi
    read -t 0.002 -u $tick || true
  done
  [ -s "$T/pid.$victim" ] || fail "chunk $victim never started under parallel"
  pid=$(cat "$T/pid.$victim")
  kill -STOP "$pid" 2>/dev/null || true
  kill -9 "$pid" 2>/dev/null || true
  wait $par 2>/dev/null || true  # parallel reports the killed chunk
  count_victim
  [ $VN -lt 200 ] && break
  [ $try -lt 6 ] || fail "chunk $victim finished before it was killed in 6 tries; make it slower"
done
# Every frame file present is whole (it opens and has all vertices).
for f in "$T"/chunks/spot.*.obj; do
  cmp -s "$f" "$T/whole/$(basename "$f")" || fail "$(basename "$f") is not whole after SIGKILL"
done
# The resume writes only what is missing: the whole frames keep their inode.
whole_frames "$T/chunks" "$T/whole" >"$T/whole.list"
inodes_of "$T/chunks" "$T/whole.list" >"$T/inodes.before"
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames $RANGE --chunk $victim/4 --resume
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
echo "4 chunks in parallel; chunk $victim killed after $VN of its frames (try $try) and resumed: identical to one run; moved vertex found"
