#!/usr/bin/env bash
# deform --dry-run against real kills: after a run is SIGKILLed, --resume --dry-run changes
# nothing in the folder (names, inodes, sizes, mtimes, the folder's own mtime), and lists as
# "skip" exactly the frames the real --resume then leaves, and as new/missing/damaged exactly
# those it writes. Without --resume it fails as the run does (73, same message); the same for
# another job's folder; a point cache is one line, with the frames it would fill.
source "$(dirname "$0")/lib.sh"
need python3
N=300
mkdir "$T/frames" "$T/pc"
dir_state() { { stat -c '. %i %s %y' "$1"; snapshot "$1"; }; }

# --- An empty folder: all new, nothing written.
before=$(dir_state "$T/frames")
run "$FCD" deform "$ANIM" "$MESH" -o "$T/frames" --frames 1-5 --dry-run
[ $RC -eq 0 ] || fail "dry run into an empty folder exited $RC: $(cat "$T/err")"
[ "$(grep -c '^new ' "$T/out")" -eq 5 ] || fail "expected 5 new lines: $(cat "$T/out")"
[ "$(dir_state "$T/frames")" = "$before" ] || fail "the dry run into an empty folder changed it"

# --- A run killed part way.
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/frames" --frames 1-$N --threads 1 &
pid=$!
wait_for '[ "$(count_frames "$T/frames")" -ge 20 ]' 30 || { kill -9 $pid; fail "no frames within 30 s"; }
kill -9 $pid
wait $pid 2>/dev/null || true
[ "$(count_frames "$T/frames")" -lt $N ] || fail "the run finished before it was killed; make it longer"
rm -f "$T/frames/spot.0003.obj"  # recorded, then gone
before=$(dir_state "$T/frames")
run "$FCD" deform "$ANIM" "$MESH" -o "$T/frames" --frames 1-$N --resume --dry-run
[ $RC -eq 0 ] || fail "--resume --dry-run after SIGKILL exited $RC: $(cat "$T/err")"
[ "$(dir_state "$T/frames")" = "$before" ] ||
  fail "the dry run changed the folder: $(diff <(echo "$before") <(dir_state "$T/frames") | head -4 | tr '\n' ' ')"
grep -q '^missing .*spot\.0003\.obj frame 3:' "$T/out" || fail "frame 3 (deleted) is not 'missing': $(grep 'frame 3:' "$T/out")"
[ "$(grep -cE '^(new|missing|damaged|replace|skip) ' "$T/out")" -eq $N ] || fail "not one line per frame"
sed -n 's/^skip .* frame \([0-9]*\):.*/\1/p' "$T/out" | sort -n >"$T/dry.skip"
sed -n 's/^\(new\|missing\|damaged\|replace\) .* frame \([0-9]*\):.*/\2/p' "$T/out" | sort -n >"$T/dry.write"
[ -s "$T/dry.skip" ] || fail "the dry run found no whole frame after the kill"
set +e
"$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/frames" --frames 1-$N --resume --threads 2 2>"$T/log"
rc=$?
set -e
[ $rc -eq 0 ] || fail "--resume exited $rc"
written_frames "$T/log" >"$T/real.write"
cmp -s "$T/dry.write" "$T/real.write" ||
  fail "the dry run said it would write $(wc -l <"$T/dry.write") frames, the run wrote $(wc -l <"$T/real.write"): $(diff "$T/dry.write" "$T/real.write" | head -4 | tr '\n' ' ')"

# --- Without --resume: the run's error and exit code, and nothing written by either.
before=$(dir_state "$T/frames")
run "$FCD" deform "$ANIM" "$MESH" -o "$T/frames" --frames 1-$N --dry-run
dry_rc=$RC dry_err=$(cat "$T/err")
[ "$(dir_state "$T/frames")" = "$before" ] || fail "a refused dry run changed the folder"
run "$FCD" deform "$ANIM" "$MESH" -o "$T/frames" --frames 1-$N
[ $dry_rc -eq 73 ] && [ $RC -eq 73 ] || fail "collision: dry run $dry_rc, run $RC (expected 73)"
[ "$dry_err" = "$(cat "$T/err")" ] || fail "dry run said '$dry_err', the run '$(cat "$T/err")'"
# Another job's folder.
run "$FCD" deform "$DATA/anim/twist.json" "$MESH" -o "$T/frames" --frames 1-$N --resume --dry-run
dry_rc=$RC dry_err=$(cat "$T/err")
run "$FCD" deform "$DATA/anim/twist.json" "$MESH" -o "$T/frames" --frames 1-$N --resume
[ $dry_rc -eq 73 ] && [ $RC -eq 73 ] && [ "$dry_err" = "$(cat "$T/err")" ] ||
  fail "another job: dry run $dry_rc '$dry_err', run $RC '$(cat "$T/err")'"

# --- A point cache, half filled: one file, the frames it would fill.
deform -o "$T/pc" --frames 1-40 --format pc2 --chunk 1/2
before=$(dir_state "$T/pc")
run "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/pc" --frames 1-40 --format pc2 --resume --dry-run
[ $RC -eq 0 ] || fail "point cache dry run exited $RC: $(cat "$T/err")"
[ "$(dir_state "$T/pc")" = "$before" ] || fail "the point cache dry run changed the folder"
[ "$(grep -c '"event":"planned"' "$T/err")" -eq 1 ] || fail "expected one planned event: $(cat "$T/err")"
python3 - "$T/err" <<'PY' || fail "the planned event of the point cache is wrong: $(grep planned "$T/err")"
import json, sys
e = next(json.loads(l) for l in open(sys.argv[1]) if '"event":"planned"' in l)
assert e["event"] == "planned" and e["file"].endswith("/spot.pc2") and e["action"] == "new", e
fill = {f["frame"]: f["action"] for f in e["fill"]}
assert all(fill[f] == "skip" for f in range(1, 21)) and all(fill[f] == "new" for f in range(21, 41)), fill
PY
run "$FCD" deform "$ANIM" "$MESH" -o "$T/pc" --frames 1-40 --format pc2 --resume --dry-run
grep -q '^  skip frames 1-20$' "$T/out" && grep -q '^  new frames 21-40$' "$T/out" ||
  fail "the point cache's frames are not listed in runs: $(cat "$T/out")"
echo "dry run: ok"
