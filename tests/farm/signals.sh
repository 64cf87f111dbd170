#!/usr/bin/env bash
# SIGINT and SIGTERM end a run within a moment (0.2 s promised, 0.5 s allowed here) with 130 and
# 143, at any moment, including while a long glb sequence is being encoded: only whole frames, no
# temporaries, no final .glb of an interrupted glb run, the frames written before the signal in
# the manifest (the journal folded into it). A full disk (file-size limit) and an unwritable
# folder fail fast with 74 and 73; a point cache that could not get its space leaves no .partial.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
# Sends SIG$1 to $2; sets RC to its exit status and MS to the milliseconds until it ended.
# GONE=1 when $2 had already ended (the signal came too late to test anything).
stop_ms() {
  local t0
  t0=$(now_ms)
  GONE=0
  kill -$1 $2 2>/dev/null || GONE=1
  set +e; wait $2; RC=$?; set -e
  MS=$(( $(now_ms) - t0 ))
  # Exit 0: it had finished, not yet reaped, when the signal came.
  [ $RC -ne 0 ] || GONE=1
}

# --- glb of 3000 frames, interrupted while frames are computed and while it is encoded.
mkdir "$T/glb-clean"
t0=$(now_ms)
deform -o "$T/glb-clean" --frames 1-3000 --format glb --threads 1
dur=$(( $(now_ms) - t0 ))
for spec in "INT 10" "TERM 45" "INT 80"; do
  read -r sig pct <<<"$spec"
  # A run may be faster than the one timed (a busy machine): should it end before the signal,
  # the signal is sent earlier (at most three tries).
  for try in 1 2 3; do
    d="$T/glb-$sig-$pct" && rm -rf "$d" && mkdir "$d"
    "$FCD" -q deform "$ANIM" "$MESH" -o "$d" --frames 1-3000 --format glb --threads 1 2>"$T/err" &
    pid=$!
    at=$((dur * pct / 100))
    sleep "$(printf '%d.%03d' $((at / 1000)) $((at % 1000)))"
    stop_ms $sig $pid
    [ $GONE = 1 ] || break
    pct=$((pct * 2 / 3))
  done
  [ $GONE = 0 ] || fail "glb, SIG$sig: every run ended before the signal"
  want=130; [ $sig = TERM ] && want=143
  [ $RC -eq $want ] || fail "glb, SIG$sig after $at ms of a $dur ms run: exit $RC, expected $want"
  [ "$MS" -le $((500 * SLOW)) ] || fail "glb, SIG$sig after $at ms of a $dur ms run: it took $MS ms to end (at most $((500 * SLOW)))"
  no_temporaries "$d"
  [ ! -e "$d/spot.glb" ] || fail "glb, SIG$sig after $at ms: an interrupted glb run left spot.glb"
  no_journal "$d"
done
echo "glb interrupted while computing and encoding: 130/143 within 0.5 s, no spot.glb, no temporaries"

# --- OBJ frames: SIGINT, SIGTERM.
for sig in INT TERM; do
  mkdir "$T/$sig"
  "$FCD" -q deform "$ANIM" "$MESH" -o "$T/$sig" --frames 1-5000 --threads 1 &
  pid=$!
  wait_for '[ "$(count_frames "$T/$sig")" -ge 5 ]' 10 || true
  stop_ms $sig $pid
  want=130; [ $sig = TERM ] && want=143
  [ $RC -eq $want ] || fail "SIG$sig: exit $RC, expected $want"
  [ "$MS" -le $((500 * SLOW)) ] || fail "SIG$sig: it took $MS ms to end (at most $((500 * SLOW)))"
  no_temporaries "$T/$sig"
  no_journal "$T/$sig"
  [ "$(count_frames "$T/$sig")" -ge 1 ] || fail "SIG$sig: no frame was written before the signal"
  # Every frame present is whole and vouched for by the manifest, which names no other.
  m="$T/$sig/spot.obj.manifest.json"
  [ -f "$m" ] || fail "SIG$sig: no manifest spot.obj.manifest.json after the signal"
  manifest_agrees "$T/$sig" spot.obj.manifest.json || fail "SIG$sig: the manifest disagrees with the frames"
  [ "$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["frames"]))' "$m")" -eq "$(count_frames "$T/$sig")" ] ||
    fail "SIG$sig: the frames written before the signal are not all in the manifest"
  # Resume finishes the job from the manifest.
  "$FCD" -q deform "$ANIM" "$MESH" -o "$T/$sig" --frames 1-60 --resume
done

# File-size limit: the write fails with EFBIG, exit 74, naming the file, nothing left behind.
mkdir "$T/limit"
set +e
err=$( (ulimit -f 100; "$FCD" deform "$ANIM" "$MESH" -o "$T/limit" --frames 1-3) 2>&1 >/dev/null)
rc=$?
set -e
[ $rc -eq 74 ] || fail "file-size limit: exit $rc, expected 74 ($err)"
echo "$err" | grep -q "spot.0001.obj" || fail "file-size limit: message does not name the file: $err"
no_temporaries "$T/limit"
[ -z "$(ls "$T/limit" | grep '\.obj$' || true)" ] || fail "file-size limit: a frame file was left"
# The same for a point cache, whose blocks are reserved before the first frame.
set +e
err=$( (ulimit -f 100; "$FCD" deform "$ANIM" "$MESH" -o "$T/limit" --frames 1-60 --format pc2) 2>&1 >/dev/null)
rc=$?
set -e
[ $rc -eq 74 ] || fail "file-size limit, pc2: exit $rc, expected 74 ($err)"
echo "$err" | grep -q "spot.pc2" || fail "file-size limit, pc2: message does not name the file: $err"
no_temporaries "$T/limit"
[ ! -e "$T/limit/spot.pc2" ] || fail "file-size limit, pc2: the cache was left"
[ ! -e "$T/limit/.spot.pc2.partial" ] || fail "file-size limit, pc2: .spot.pc2.partial was left though no frame was recorded"
no_journal "$T/limit"

# A folder that cannot be written: 73 before any work. Root ignores permission bits, so use a
# read-only tmpfs where this process may mount one.
mkdir "$T/ro"
if [ "$(id -u)" -ne 0 ]; then
  chmod 555 "$T/ro"
elif ! mount -t tmpfs -o size=1m,ro tmpfs "$T/ro" 2>/dev/null; then
  echo "note: cannot mount a read-only tmpfs here; unwritable-folder case skipped"
  echo "signals and disk limits behave as documented"; exit 0
fi
set +e
err=$("$FCD" deform "$ANIM" "$MESH" -o "$T/ro" 2>&1 >/dev/null); rc=$?
set -e
[ "$(id -u)" -eq 0 ] && umount "$T/ro"
[ $rc -eq 73 ] || fail "read-only folder: exit $rc, expected 73 ($err)"
echo "signals and disk limits behave as documented"
