#!/usr/bin/env bash
# Behaviour 10 of the farm contract: a full disk (a small tmpfs, ENOSPC) with --threads 2 exits
# 74 and leaves no temporaries; every frame finished before it stays recorded, so a --resume
# after making room writes only the others (the finished ones keep their inode), and the folder
# ends equal to a clean run. A point cache that could not get its space leaves no .partial.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
D="$T/full"
mkdir "$D" "$T/clean"
mount -t tmpfs -o size=4m tmpfs "$D" 2>/dev/null || skip "cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN)"
trap 'umount "$D" 2>/dev/null || umount -l "$D" 2>/dev/null; rm -rf "$T"' EXIT
deform -o "$T/clean" --frames 1-100 --threads 2

# --- OBJ frames, two at a time, until the tmpfs is full (three sizes: three places to fail).
for size in 3500k 4m 4700k; do
  umount "$D"
  mount -t tmpfs -o size=$size tmpfs "$D"
  run "$FCD" -q deform "$ANIM" "$MESH" -o "$D" --frames 1-100 --threads 2
  [ $RC -eq 74 ] || fail "disk full ($size): exit $RC, expected 74 ($(cat "$T/err"))"
  [ -s "$T/err" ] || fail "disk full ($size): no message"
  no_temporaries "$D"
  whole_frames "$D" "$T/clean" >"$T/whole"
  [ "$(count_frames "$D")" -eq "$(wc -l <"$T/whole")" ] || fail "disk full ($size): a frame file that is not whole was left"
  [ -s "$T/whole" ] || fail "test set-up: no frame fitted into the $size tmpfs"
  inodes_of "$D" "$T/whole" >"$T/inodes.before"
  mount -o remount,size=64m "$D" || fail "cannot enlarge the tmpfs"
  set +e
  "$FCD" --log-json deform "$ANIM" "$MESH" -o "$D" --frames 1-100 --threads 2 --resume 2>"$T/log"
  rc=$?
  set -e
  [ $rc -eq 0 ] || fail "disk full ($size): --resume after making room exited $rc: $(grep -v '"frame_' "$T/log" | head -2)"
  written_frames "$T/log" >"$T/written"
  again=$(comm -12 <(sort "$T/whole") <(sort "$T/written") | wc -l)
  [ "$again" -eq 0 ] ||
    fail "disk full ($size): --resume rewrote $again of the $(wc -l <"$T/whole") frames finished before the disk filled (they were not recorded): $(comm -12 <(sort "$T/whole") <(sort "$T/written") | tr '\n' ' ')"
  inodes_of "$D" "$T/whole" >"$T/inodes.after"
  cmp -s "$T/inodes.before" "$T/inodes.after" || fail "disk full ($size): frames finished before changed inode over --resume"
  no_temporaries "$D"
  no_journal "$D"
  diff -r "$T/clean" "$D" >/dev/null || fail "disk full ($size), then --resume: the folder differs from a clean run: $(diff -rq "$T/clean" "$D" | head -3)"
  echo "disk full ($size): exit 74, $(wc -l <"$T/whole") finished frames recorded and kept by --resume"
done

# --- A point cache that does not fit: exit 74, nothing left (no frame was recorded).
for fmt in pc2 mdd; do
  umount "$D"
  mount -t tmpfs -o size=1m tmpfs "$D"
  run "$FCD" -q deform "$ANIM" "$MESH" -o "$D" --frames 1-100 --format $fmt --threads 2
  [ $RC -eq 74 ] || fail "$fmt, disk full: exit $RC, expected 74 ($(cat "$T/err"))"
  grep -q "spot.$fmt" "$T/err" || fail "$fmt, disk full: the message does not name the file: $(cat "$T/err")"
  [ ! -e "$D/.spot.$fmt.partial" ] || fail "$fmt, disk full: .spot.$fmt.partial left though no frame was recorded"
  [ ! -e "$D/spot.$fmt" ] || fail "$fmt, disk full: spot.$fmt left"
  no_temporaries "$D"
  no_journal "$D"
done
echo "point caches on a full disk: exit 74, no .partial, no temporaries"
