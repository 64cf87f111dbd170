#!/usr/bin/env bash
# SIGINT and SIGTERM end a run with 130 and 143, leaving only whole frames and no temporaries;
# a full disk (file-size limit) and an unwritable folder fail fast with 74 and 73.
source "$(dirname "$0")/lib.sh"
for sig in INT TERM; do
  mkdir "$T/$sig"
  "$FCD" -q deform "$ANIM" "$MESH" -o "$T/$sig" --frames 1-5000 --threads 1 &
  pid=$!
  for _ in $(seq 100); do [ "$(ls "$T/$sig" | wc -l)" -ge 5 ] && break; sleep 0.05; done
  kill -$sig $pid
  set +e; wait $pid; rc=$?; set -e
  want=130; [ $sig = TERM ] && want=143
  [ $rc -eq $want ] || fail "SIG$sig: exit $rc, expected $want"
  no_temporaries "$T/$sig"
  [ -f "$T/$sig/spot.manifest.json" ] || fail "SIG$sig: frames written before the signal are not in the manifest"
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
