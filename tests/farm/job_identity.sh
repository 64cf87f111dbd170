#!/usr/bin/env bash
# Behaviours 2, 3 and 7 of the farm contract, and the OBJ and PC2 of one mesh in one folder:
# - a run into a folder whose manifest records another job (description, mesh, an option that
#   changes the bytes, the tool version; for a sequence file the frame range) exits 73 naming
#   what differs and writes nothing; --overwrite replaces the other job;
# - chunks of one job merge in any order without flags; a chunk run again without flags exits 73;
# - the OBJ frames and the PC2 of one mesh have separate manifests and never touch each other;
# - a --name that ends in .manifest.json, .journal or .partial, or contains .tmp-, exits 2;
# - two different jobs started at once into one folder: exactly one wins, the other exits 73,
#   and the folder is the winner's clean run with a manifest that agrees with the files.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
MAN=spot.obj.manifest.json
# Job B: the same description file name, one value changed.
mkdir "$T/b" "$T/m"
python3 - "$ANIM" "$T/b/taper_twist.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d['channels'][0]['keys'][1]['curve']['values'][4] = 0.45
json.dump(d, open(sys.argv[2], 'w'), indent=2)
PY
ANIM_B="$T/b/taper_twist.json"
# Another mesh of the same file name: one coordinate moved.
awk '!done && /^v / {$2 = $2 + 0.01; done = 1} {print}' "$MESH" >"$T/m/spot.obj"

# $1: folder, $2: a word the message must contain, then the run's arguments: exit 73 naming
# "another job" and the difference, nothing written.
refused() {
  local dir=$1 word=$2
  shift 2
  snapshot "$dir" >"$T/snap.before"
  run "$FCD" deform "$@" -o "$dir"
  [ $RC -eq 73 ] || fail "another job ($word differs): exit $RC, expected 73 ($(head -2 "$T/err"))"
  grep -qi "another job" "$T/err" || fail "another job ($word differs): the message does not say 'another job': $(cat "$T/err")"
  grep -qiE -- "$word" "$T/err" || fail "another job ($word differs): the message does not name '$word': $(cat "$T/err")"
  snapshot "$dir" >"$T/snap.after"
  diff "$T/snap.before" "$T/snap.after" >/dev/null ||
    fail "another job ($word differs) was refused but the folder changed: $(diff "$T/snap.before" "$T/snap.after" | head -4 | tr '\n' ' ')"
}

# --- Job A's frames 1-24; other jobs' frames 25-48 (no frame file in common) are refused.
mkdir "$T/a"
deform -o "$T/a" --frames 1-24
refused "$T/a" description "$ANIM_B" "$MESH" --frames 25-48
refused "$T/a" description "$ANIM_B" "$MESH" --frames 25-48 --resume
refused "$T/a" mesh "$ANIM" "$T/m/spot.obj" --frames 25-48
refused "$T/a" precision "$ANIM" "$MESH" --frames 25-48 --precision 5
refused "$T/a" normals "$ANIM" "$MESH" --frames 25-48 --normals none
refused "$T/a" name "$ANIM" "$MESH" --frames 25-48 --format obj --name "{stem}_{frame:04}.{ext}"
[ -f "$T/a/$MAN" ] || fail "no manifest $MAN after a run ($(ls "$T/a" | grep -v '^spot\.[0-9]*\.obj$' | tr '\n' ' '))"
cp "$T/a/$MAN" "$T/manifest.a"
python3 - "$T/a/$MAN" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); m['tool_version'] = '0.0.1-older'
open(sys.argv[1], 'w').write(json.dumps(m, indent=2) + '\n')
PY
refused "$T/a" "version|0\.0\.1-older" "$ANIM" "$MESH" --frames 25-48
cp "$T/manifest.a" "$T/a/$MAN"
# --overwrite replaces the other job: B's frames, B's manifest, nothing of A vouched for.
mkdir "$T/cleanB"
"$FCD" -q deform "$ANIM_B" "$MESH" -o "$T/cleanB" --frames 25-48
run "$FCD" -q deform "$ANIM_B" "$MESH" -o "$T/a" --frames 25-48 --overwrite
[ $RC -eq 0 ] || fail "--overwrite over another job exited $RC: $(cat "$T/err")"
[ "$(manifest_field "$T/a/$MAN" '["animation"]["checksum"]')" = "$(xxh "$ANIM_B")" ] ||
  fail "--overwrite over another job: the manifest is not the new job's"
[ "$(python3 -c 'import json,sys; print(min(e["frame"] for e in json.load(open(sys.argv[1]))["frames"]))' "$T/a/$MAN")" -ge 25 ] ||
  fail "--overwrite over another job: the manifest still vouches for the old job's frames"
manifest_agrees "$T/a" $MAN || fail "--overwrite over another job: the manifest disagrees with the files"
for f in $(seq 25 48); do
  n=$(printf 'spot.%04d.obj' $f)
  cmp -s "$T/a/$n" "$T/cleanB/$n" || fail "--overwrite over another job: $n is not the new job's"
done
echo "another job's manifest: 73 naming the difference, nothing written; --overwrite replaces it"

# Sequence files: the frame range and the format options are the job's identity too.
mkdir "$T/pc2" "$T/ply" "$T/drc"
deform -o "$T/pc2" --frames 1-48 --format pc2
refused "$T/pc2" frame "$ANIM" "$MESH" --frames 1-60 --format pc2
deform -o "$T/ply" --frames 1-2 --format ply
refused "$T/ply" ascii "$ANIM" "$MESH" --frames 3-4 --format ply --ascii
deform -o "$T/drc" --frames 1-2 --format draco
refused "$T/drc" draco "$ANIM" "$MESH" --frames 3-4 --format draco --draco-bits 12
echo "sequence range, --ascii and draco options are part of the identity"

# --- Chunks of one job, one after another in any order, without flags: one whole run.
mkdir "$T/whole" "$T/chunks"
deform -o "$T/whole" --frames 1-96
for c in 4 2 3 1; do
  run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames 1-96 --chunk $c/4
  [ $RC -eq 0 ] || fail "chunk $c/4 after other chunks of the same job exited $RC: $(cat "$T/err")"
done
no_journal "$T/chunks"
diff -r "$T/whole" "$T/chunks" >/dev/null || fail "chunks 4 2 3 1 one after another differ from one whole run: $(diff -rq "$T/whole" "$T/chunks" | head -3)"
# (The contract says no more than the exit status here: the frames must stay the same files and
# the manifest the same bytes.)
snapshot "$T/chunks" | grep -v '^\./spot\.obj\.manifest\.json ' >"$T/snap.before"
cp "$T/chunks/$MAN" "$T/manifest.chunks"
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks" --frames 1-96 --chunk 2/4
[ $RC -eq 73 ] || fail "chunk 2/4 again without --overwrite or --resume: exit $RC, expected 73"
snapshot "$T/chunks" | grep -v '^\./spot\.obj\.manifest\.json ' >"$T/snap.after"
diff "$T/snap.before" "$T/snap.after" >/dev/null ||
  fail "chunk 2/4 again was refused but the folder changed: $(diff "$T/snap.before" "$T/snap.after" | grep '^[<>]' | head -4 | tr '\n' ' ')"
cmp -s "$T/manifest.chunks" "$T/chunks/$MAN" || fail "chunk 2/4 again was refused but the manifest changed"
echo "chunks merge in any order; a chunk again without flags: 73"

# --- The OBJ frames and the PC2 of one mesh in one folder.
mkdir "$T/obj1" "$T/pc21" "$T/union" "$T/mixed"
deform -o "$T/obj1" --frames 1-48
deform -o "$T/pc21" --frames 1-48 --format pc2
common=$(comm -12 <(ls -A "$T/obj1" | sort) <(ls -A "$T/pc21" | sort) | tr '\n' ' ')
[ -z "$common" ] || fail "the OBJ frames and the PC2 of one mesh both write: $common"
[ -f "$T/pc21/spot.pc2.manifest.json" ] || fail "no spot.pc2.manifest.json beside spot.pc2"
cp -a "$T/obj1/." "$T/pc21/." "$T/union/"
deform -o "$T/mixed" --frames 1-48
deform -o "$T/mixed" --frames 1-48 --format pc2
diff -r "$T/union" "$T/mixed" >/dev/null || fail "OBJ then PC2 into one folder: not the two clean runs side by side: $(diff -rq "$T/union" "$T/mixed" | head -3)"
for fmt in obj pc2; do
  set +e
  "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/mixed" --frames 1-48 --format $fmt --resume 2>"$T/log"
  rc=$?
  set -e
  [ $rc -eq 0 ] || fail "$fmt --resume in the mixed folder exited $rc: $(head -2 "$T/log")"
  [ -z "$(written_frames "$T/log")" ] || fail "$fmt --resume after the other format's run rewrote frames: $(written_frames "$T/log" | head -5 | tr '\n' ' ')"
done
rm -rf "$T/mixed" && mkdir "$T/mixed"
deform -o "$T/mixed" --frames 1-48 & p1=$!
deform -o "$T/mixed" --frames 1-48 --format pc2 & p2=$!
wait $p1 || fail "OBJ and PC2 at once into one folder: the OBJ run failed"
wait $p2 || fail "OBJ and PC2 at once into one folder: the PC2 run failed"
diff -r "$T/union" "$T/mixed" >/dev/null || fail "OBJ and PC2 at once into one folder: not the two clean runs side by side"
echo "OBJ and PC2 of one mesh in one folder: separate manifests, neither touches the other"

# --- Reserved names for --name: exit 2, nothing written.
mkdir "$T/names"
for spec in "obj {stem}.{frame:04}.manifest.json" "obj {stem}.{frame:04}.journal" \
            "obj {stem}.{frame:04}.obj.partial" "obj {stem}.{frame:04}.tmp-1.obj" \
            "obj {stem}.tmp-{frame:04}.obj" "pc2 {stem}.pc2.partial" "pc2 {stem}.manifest.json" \
            "pc2 .{stem}.pc2.journal"; do
  read -r fmt name <<<"$spec"
  run "$FCD" deform "$ANIM" "$MESH" -o "$T/names" --frames 1-3 --format $fmt --name "$name"
  [ $RC -eq 2 ] || fail "--name '$name' (a reserved name) --format $fmt: exit $RC, expected 2"
  [ -z "$(ls -A "$T/names")" ] || fail "--name '$name' was refused but wrote: $(ls -A "$T/names" | tr '\n' ' ')"
done
echo "reserved names for --name: exit 2, nothing written"

# --- Two different jobs at once into one folder, neither with --overwrite (5 times).
RANGE=1-300
mkdir "$T/runA" "$T/runB"
deform -o "$T/runA" --frames $RANGE --threads 1
"$FCD" -q deform "$ANIM_B" "$MESH" -o "$T/runB" --frames $RANGE --threads 1
for trial in 1 2 3 4 5; do
  rm -rf "$T/race" && mkdir "$T/race"
  if [ $((trial % 2)) -eq 1 ]; then
    "$FCD" -q deform "$ANIM" "$MESH" -o "$T/race" --frames $RANGE --threads 1 2>"$T/errA" & pa=$!
    "$FCD" -q deform "$ANIM_B" "$MESH" -o "$T/race" --frames $RANGE --threads 1 2>"$T/errB" & pb=$!
  else
    "$FCD" -q deform "$ANIM_B" "$MESH" -o "$T/race" --frames $RANGE --threads 1 2>"$T/errB" & pb=$!
    "$FCD" -q deform "$ANIM" "$MESH" -o "$T/race" --frames $RANGE --threads 1 2>"$T/errA" & pa=$!
  fi
  set +e
  wait $pa; ra=$?
  wait $pb; rb=$?
  set -e
  case "$ra $rb" in
    "0 73") winner=runA; grep -qi "another job" "$T/errB" || fail "trial $trial: the loser's message: $(cat "$T/errB")" ;;
    "73 0") winner=runB; grep -qi "another job" "$T/errA" || fail "trial $trial: the loser's message: $(cat "$T/errA")" ;;
    *) fail "trial $trial: two jobs at once into one folder exited $ra (A) and $rb (B); expected one 0 and one 73" ;;
  esac
  manifest_agrees "$T/race" $MAN || fail "trial $trial: the manifest's checksums disagree with the files"
  no_journal "$T/race"
  diff -r "$T/$winner" "$T/race" >/dev/null ||
    fail "trial $trial: the folder is not the winner's ($winner) clean run: $(diff -rq "$T/$winner" "$T/race" | head -3)"
done
# One after another: chunk 1/2 of A, then chunk 2/2 of B.
rm -rf "$T/race" && mkdir "$T/race"
deform -o "$T/race" --frames $RANGE --chunk 1/2
refused "$T/race" description "$ANIM_B" "$MESH" --frames $RANGE --chunk 2/2
echo "two jobs into one folder: one wins, the other exits 73; chunk 2/2 of another job: 73"
