#!/usr/bin/env bash
# Behaviours 12 and 6 of the farm contract. The output folder swapped for a symlink mid-run:
# every later output still lands in the original folder, nothing in the symlink's target.
# Symlinks planted at the names a run creates (frames, .spot.pc2.partial, temporaries, manifest,
# journal; before the run and, for frames, during it) are never followed: nothing is written
# outside the output folder, every symlink's target is unchanged, the final files are regular.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
mkdir "$T/outside" "$T/clean" "$T/cleanpc2"
for n in frame manifest partial tmp late; do echo "precious $n" >"$T/outside/$n"; done
deform -o "$T/clean" --frames 1-600 --threads 1
deform -o "$T/cleanpc2" --frames 1-1000 --format pc2
outside_unchanged() {
  snapshot "$T/outside" >"$T/outside.now"
  diff "$T/outside.before" "$T/outside.now" >/dev/null ||
    fail "$1: something was written outside the output folder: $(diff "$T/outside.before" "$T/outside.now" | grep '^[<>]' | head -3 | tr '\n' ' ')"
  for n in frame manifest partial tmp late; do
    [ "$(cat "$T/outside/$n")" = "precious $n" ] || fail "$1: the symlink target outside/$n was written through"
  done
}
regular() { [ -f "$1" ] && [ ! -L "$1" ] || fail "$2: $(basename "$1") is not a regular file after the run"; }
snapshot "$T/outside" >"$T/outside.before"

# --- The output folder swapped for a symlink mid-run (OBJ frames, then a PC2).
for fmt in obj pc2; do
  out="$T/run-$fmt" else="$T/elsewhere-$fmt"
  mkdir "$out" "$else"
  if [ $fmt = obj ]; then
    "$FCD" -q deform "$ANIM" "$MESH" -o "$out" --frames 1-600 --threads 1 2>"$T/err5" &
    pid=$!
    wait_for '[ "$(count_frames "$out")" -ge 20 ]' 20 || { kill -9 $pid; fail "obj: no frames appeared"; }
  else
    "$FCD" -q deform "$ANIM" "$MESH" -o "$out" --frames 1-1000 --format pc2 --threads 1 2>"$T/err5" &
    pid=$!
    wait_for '[ -e "$out/.spot.pc2.partial" ]' 20 || { kill -9 $pid; fail "pc2: no .spot.pc2.partial appeared"; }
  fi
  kill -STOP $pid
  [ ! -e "$out/spot.pc2" ] && [ "$(count_frames "$out")" -lt 600 ] || { kill -9 $pid; fail "$fmt: the run finished before the swap"; }
  mv "$out" "$out.old"
  ln -s "$else" "$out"
  kill -CONT $pid
  set +e; wait $pid; rc=$?; set -e
  [ -z "$(ls -A "$else")" ] || fail "$fmt: after the output folder was swapped for a symlink, the run wrote into its target: $(ls -A "$else" | head -5 | tr '\n' ' ')"
  [ $rc -eq 0 ] || fail "$fmt: the run whose folder was swapped mid-run exited $rc: $(cat "$T/err5")"
  if [ $fmt = obj ]; then
    diff -r "$T/clean" "$out.old" >/dev/null || fail "obj: the original folder is not a clean run after the swap: $(diff -rq "$T/clean" "$out.old" | head -3)"
  else
    diff -r "$T/cleanpc2" "$out.old" >/dev/null || fail "pc2: the original folder is not a clean run after the swap: $(diff -rq "$T/cleanpc2" "$out.old" | head -3)"
  fi
done
outside_unchanged "the folder swapped mid-run"
echo "output folder swapped for a symlink mid-run: everything lands in the original folder"

# --- Symlinks at frame names, the manifest and the journal, planted before a --resume.
mkdir "$T/o1"
ln -s "$T/outside/frame" "$T/o1/spot.0005.obj"
ln -s "$T/outside/new-frame" "$T/o1/spot.0007.obj"  # dangling: following it would create it
ln -s "$T/outside/manifest" "$T/o1/spot.obj.manifest.json"
ln -s "$T/outside/new-journal" "$T/o1/.spot.obj.journal"
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/o1" --frames 1-10 --resume
outside_unchanged "symlinks at frame, manifest and journal names"
[ $RC -eq 0 ] || fail "symlinks at frame, manifest and journal names: --resume exited $RC: $(cat "$T/err")"
for n in spot.0005.obj spot.0007.obj spot.obj.manifest.json; do regular "$T/o1/$n" "symlinks planted"; done
for f in $(seq 1 10); do
  n=$(printf 'spot.%04d.obj' $f)
  cmp -s "$T/o1/$n" "$T/clean/$n" || fail "symlinks planted: $n differs from a clean run"
done
manifest_agrees "$T/o1" spot.obj.manifest.json || fail "symlinks planted: the manifest disagrees with the files"
no_journal "$T/o1"

# --- A symlink at .spot.pc2.partial (dangling, then to a file), planted before the run.
for target in new-partial partial; do
  rm -rf "$T/o2" && mkdir "$T/o2"
  ln -s "$T/outside/$target" "$T/o2/.spot.pc2.partial"
  ln -s "$T/outside/manifest" "$T/o2/spot.pc2.manifest.json"
  run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/o2" --frames 1-1000 --format pc2 --resume
  outside_unchanged "a symlink at .spot.pc2.partial ($target)"
  [ $RC -eq 0 ] || fail "a symlink at .spot.pc2.partial ($target): exit $RC: $(cat "$T/err")"
  regular "$T/o2/spot.pc2" "a symlink at .spot.pc2.partial"
  cmp -s "$T/o2/spot.pc2" "$T/cleanpc2/spot.pc2" || fail "a symlink at .spot.pc2.partial: spot.pc2 differs from a clean run"
  [ ! -L "$T/o2/spot.pc2.manifest.json" ] || fail "a symlink at the pc2 manifest name is still a symlink"
done

# --- Symlinks at temporary names: a stale one of this node (dead process) and an old one of
# another node; the run that removes them must not follow them.
mkdir "$T/probe"
see_temporary "$T/probe"
if [ -z "$NODE" ]; then
  echo "note: no temporary with a node id seen (saw '${NODE_TMP}'); temporaries planted with another node id only"
fi
dead=$(sh -c 'echo $$')
mkdir "$T/o3"
[ -n "$NODE" ] && ln -s "$T/outside/tmp" "$T/o3/.spot.0003.obj.tmp-$NODE-$dead-0badc0de"
ln -s "$T/outside/tmp" "$T/o3/.spot.0004.obj.tmp-0123456789abcdef-1-deadbeef"
touch -h -d '2 hours ago' "$T/o3/.spot.0004.obj.tmp-0123456789abcdef-1-deadbeef"
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/o3" --frames 1-10
outside_unchanged "symlinks at temporary names"
[ $RC -eq 0 ] || fail "symlinks at temporary names: exit $RC: $(cat "$T/err")"
no_temporaries "$T/o3"

# --- Symlinks planted at later frame names while the run is in progress.
mkdir "$T/o4"
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/o4" --frames 1-600 --threads 1 2>"$T/err4" &
pid=$!
wait_for '[ "$(count_frames "$T/o4")" -ge 20 ]' 20 || { kill -9 $pid; fail "no frames appeared"; }
kill -STOP $pid
[ "$(count_frames "$T/o4")" -lt 550 ] || { kill -9 $pid; fail "the run was nearly done before it was stopped; make it longer"; }
ln -s "$T/outside/late" "$T/o4/spot.0550.obj"
ln -s "$T/outside/new-late" "$T/o4/spot.0551.obj"
kill -CONT $pid
set +e; wait $pid; rc=$?; set -e
outside_unchanged "symlinks planted at frame names mid-run"
case $rc in
  0) for n in spot.0550.obj spot.0551.obj; do
       regular "$T/o4/$n" "symlinks planted mid-run"
       cmp -s "$T/o4/$n" "$T/clean/$n" || fail "symlinks planted mid-run: $n differs from a clean run"
     done ;;
  73) ;;  # refusing the planted name is fine too
  *) fail "symlinks planted at frame names mid-run: exit $rc: $(cat "$T/err4")" ;;
esac
echo "symlinks at frames, partial, temporaries, manifest, journal: never followed"

