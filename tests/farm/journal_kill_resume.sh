#!/usr/bin/env bash
# Behaviour 1 of the farm contract: the manifest (the job's identity) exists before the first
# frame is written and the journal while the run is in progress and after SIGKILL; --resume
# after SIGKILL writes only the frames that are not whole, and whole frames keep their inode;
# cycles of (--resume; kill -9 after 0.25 s) advance every time and end with a folder
# byte-identical to a clean run. Behaviour 5 for per-frame files: --resume rewrites the damaged
# frames, and only those.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
N=400
RANGE=1-$N
MAN=spot.obj.manifest.json
JOURNAL=.spot.obj.journal
mkdir "$T/clean" "$T/out"
deform -o "$T/clean" --frames $RANGE --threads 1
all="$(seq 1 $N)"

# Every per-frame file present in $1 is byte-identical to the clean run's.
only_whole() {
  local n_all n_whole
  n_all=$(count_frames "$1")
  n_whole=$(whole_frames "$1" "$T/clean" | wc -l)
  [ "$n_all" -eq "$n_whole" ] || fail "$2: $((n_all - n_whole)) frame files are not whole"
}
# --- The manifest before the first frame, the journal while running and after SIGKILL.
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/out" --frames $RANGE --threads 1 &
pid=$!
wait_for '[ "$(count_frames "$T/out")" -ge 1 ]' 20 || { kill -9 $pid; fail "no frame appeared within 20 s"; }
kill -STOP $pid
[ -f "$T/out/$MAN" ] || { kill -9 $pid; fail "the first frame was written before the manifest $MAN (folder: $(ls -A "$T/out" | grep -v '^spot\.[0-9]*\.obj$' | tr '\n' ' '))"; }
[ -f "$T/out/$JOURNAL" ] || { kill -9 $pid; fail "no journal $JOURNAL while the run is in progress"; }
[ "$(count_frames "$T/out")" -lt $N ] || fail "the run finished before it was stopped; make it longer"
[ "$(manifest_field "$T/out/$MAN" '["mesh"]["checksum"]')" = "$(xxh "$MESH")" ] ||
  fail "the manifest written before the first frame does not carry the mesh checksum"
[ "$(manifest_field "$T/out/$MAN" '["animation"]["checksum"]')" = "$(xxh "$ANIM")" ] ||
  fail "the manifest written before the first frame does not carry the description checksum"
kill -CONT $pid
sleep 0.05
kill -9 $pid
wait $pid 2>/dev/null || true
[ -f "$T/out/$JOURNAL" ] || fail "no journal $JOURNAL after SIGKILL"
[ -f "$T/out/$MAN" ] || fail "no manifest $MAN after SIGKILL"
only_whole "$T/out" "after SIGKILL"
whole_frames "$T/out" "$T/clean" >"$T/whole"
[ "$(wc -l <"$T/whole")" -lt $N ] || fail "the killed run had finished; make it longer"
inodes_of "$T/out" "$T/whole" >"$T/inodes.before"
set +e
"$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/out" --frames $RANGE --threads 1 --resume 2>"$T/log"
rc=$?
set -e
[ $rc -eq 0 ] || fail "--resume after SIGKILL exited $rc: $(grep -v frame_ "$T/log" | head -3)"
written_frames "$T/log" >"$T/written"
again=$(comm -12 <(sort "$T/whole") <(sort "$T/written") | wc -l)
[ "$again" -eq 0 ] ||
  fail "--resume after SIGKILL rewrote $again of the $(wc -l <"$T/whole") frames that were whole (first: $(comm -12 <(sort "$T/whole") <(sort "$T/written") | sort -n | head -1))"
[ "$(sort -n "$T/whole" "$T/written" | tr '\n' ' ')" = "$(echo $all) " ] ||
  fail "--resume after SIGKILL did not write exactly the frames that were missing"
inodes_of "$T/out" "$T/whole" >"$T/inodes.after"
cmp -s "$T/inodes.before" "$T/inodes.after" ||
  fail "whole frames changed inode over --resume: $(diff "$T/inodes.before" "$T/inodes.after" | grep '^>' | head -3 | tr '\n' ' ')"
no_journal "$T/out"
no_temporaries "$T/out"
diff -r "$T/clean" "$T/out" >/dev/null || fail "kill + --resume: the folder differs from a clean run: $(diff -rq "$T/clean" "$T/out" | head -3)"
echo "kill + resume: wrote only the $(wc -l <"$T/written") missing frames, $(wc -l <"$T/whole") whole ones kept"

# --- Cycles of (--resume; kill -9 after 0.25 s), from an empty folder, until a run ends.
# A cycle must outlast a --resume's start (reading the mesh, checking the frames on disk): on a
# slow machine or under AddressSanitizer it is twice what a --resume of the whole clean folder
# takes, when that is more.
rm -rf "$T/out" "$T/noop" && cp -a "$T/clean" "$T/noop"
t0=$(now_ms)
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/noop" --frames $RANGE --threads 1 --resume
cycle_ms=$(( 2 * ($(now_ms) - t0) ))
[ $cycle_ms -ge 250 ] || cycle_ms=250
cycle_s=$(printf '%d.%03d' $((cycle_ms / 1000)) $((cycle_ms % 1000)))
rm -rf "$T/noop" && mkdir "$T/out"
cycles=0
while :; do
  cycles=$((cycles + 1))
  [ $cycles -le 60 ] || fail "60 cycles of (--resume; kill -9 after $cycle_s s) did not finish the job"
  whole_frames "$T/out" "$T/clean" >"$T/whole"
  inodes_of "$T/out" "$T/whole" >"$T/inodes.before"
  "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/out" --frames $RANGE --threads 1 --resume 2>"$T/log" &
  pid=$!
  sleep $cycle_s
  kill -9 $pid 2>/dev/null || true
  set +e
  wait $pid
  rc=$?
  set -e
  written_frames "$T/log" >"$T/written"
  again=$(comm -12 <(sort "$T/whole") <(sort "$T/written") | wc -l)
  [ "$again" -eq 0 ] || fail "cycle $cycles: --resume rewrote $again frames that were whole"
  # The frames that were whole before are still the same files.
  inodes_of "$T/out" "$T/whole" >"$T/inodes.after"
  cmp -s "$T/inodes.before" "$T/inodes.after" ||
    fail "cycle $cycles: whole frames changed inode or vanished: $(diff "$T/inodes.before" "$T/inodes.after" | grep '^[<>]' | head -2 | tr '\n' ' ')"
  only_whole "$T/out" "cycle $cycles"
  if [ $rc -ne 137 ]; then
    [ $rc -eq 0 ] || fail "cycle $cycles: --resume exited $rc: $(grep -v frame_ "$T/log" | head -3)"
    break
  fi
  now=$(whole_frames "$T/out" "$T/clean" | wc -l)
  [ "$now" -gt "$(wc -l <"$T/whole")" ] ||
    fail "cycle $cycles did not advance: $now whole frames, $(wc -l <"$T/whole") before"
done
no_journal "$T/out"
no_temporaries "$T/out"
diff -r "$T/clean" "$T/out" >/dev/null ||
  fail "after $cycles (--resume; kill -9) cycles the folder differs from a clean run: $(diff -rq "$T/clean" "$T/out" | head -3)"
echo "$cycles cycles of (--resume; kill -9 after $cycle_s s): advanced every time, identical to a clean run"

# --- Damaged per-frame files: flipped byte, truncated, another frame's bytes, deleted.
flip_byte "$T/out/spot.0010.obj" 5000
truncate -s 1000 "$T/out/spot.0020.obj"
cat "$T/clean/spot.0031.obj" >"$T/out/spot.0030.obj"
rm "$T/out/spot.0040.obj"
seq 1 $N | grep -vxE '10|20|30|40' >"$T/whole"
inodes_of "$T/out" "$T/whole" >"$T/inodes.before"
set +e
"$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/out" --frames $RANGE --threads 2 --resume 2>"$T/log"
rc=$?
set -e
[ $rc -eq 0 ] || fail "--resume over damaged frames exited $rc"
[ "$(written_frames "$T/log" | tr '\n' ' ')" = "10 20 30 40 " ] ||
  fail "--resume over 4 damaged frames (10 20 30 40) wrote: $(written_frames "$T/log" | head -20 | tr '\n' ' ')"
inodes_of "$T/out" "$T/whole" >"$T/inodes.after"
cmp -s "$T/inodes.before" "$T/inodes.after" || fail "undamaged frames changed inode over --resume"
diff -r "$T/clean" "$T/out" >/dev/null || fail "--resume did not repair the damaged frames: $(diff -rq "$T/clean" "$T/out" | head -3)"
echo "damaged frame files: exactly those rewritten by --resume"
