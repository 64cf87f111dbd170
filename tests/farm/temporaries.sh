#!/usr/bin/env bash
# Behaviours 8 and 9 of the farm contract. Stale temporaries of any name (frames, manifest,
# journal) are removed by the next run into the folder: those of this node whose process is
# gone at once, those of another node when older than an hour; a fresh temporary of another
# node (a live run there) and one of a live process here are left alone. Temporaries are named
# .<name>.tmp-<16 hex node id>-<pid>-<8 hex>. Two runs in different PID namespaces (both PID 1)
# writing one folder at once both succeed and the folder equals a clean run.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
OTHER=0123456789abcdef LIVE_OTHER=1234567890abcdef
dead=$(sh -c 'echo $$')  # a process that has ended

# --- A killed run leaves a temporary of this node and a dead process; plant more around it.
D="$T/o"
mkdir "$D"
see_temporary "$D"
[ -n "$NODE_TMP" ] || skip "no temporary of a running fcdeform was seen in 300 tries; cannot learn the node id"
gone=("$NODE_TMP")
kept=()
plant() {  # $1: name, $2: age ("" for now), $3: gone or kept
  : >"$D/$1"
  [ -z "$2" ] || touch -d "$2" "$D/$1"
  if [ "$3" = gone ]; then gone+=("$1"); else kept+=("$1"); fi
}
# Another node, older than an hour: frames (in and out of this run's range), manifest, journal.
plant ".spot.0001.obj.tmp-$OTHER-1-deadbeef" '2 hours ago' gone
plant ".spot.9999.obj.tmp-$OTHER-4242-00c0ffee" '2 hours ago' gone
plant ".spot.obj.manifest.json.tmp-$OTHER-1-0badf00d" '2 hours ago' gone
plant ".spot.obj.journal.tmp-$OTHER-7-12345678" '2 hours ago' gone
# An older fcdeform's temporary (no node id), hours old.
plant ".spot.manifest.json.tmp-999999" '2 hours ago' gone
# Another node, fresh: a live run there.
plant ".spot.0003.obj.tmp-$LIVE_OTHER-1-cafebabe" '' kept
plant ".spot.obj.manifest.json.tmp-$LIVE_OTHER-1-cafebab0" '10 minutes ago' kept
plant ".spot.obj.journal.tmp-$LIVE_OTHER-1-cafebab1" '' kept
if [ -n "$NODE" ]; then
  # This node, a process that has ended: at once, however fresh.
  plant ".spot.0002.obj.tmp-$NODE-$dead-0badc0de" '' gone
  plant ".spot.8888.obj.tmp-$NODE-$dead-0badc0df" '' gone
  plant ".spot.obj.manifest.json.tmp-$NODE-$dead-0badc0e0" '' gone
  plant ".spot.obj.journal.tmp-$NODE-$dead-0badc0e1" '' gone
  # This node, a live process (this shell): left alone.
  plant ".spot.0004.obj.tmp-$NODE-$$-feedf00d" '' kept
fi
run "$FCD" -q deform "$ANIM" "$MESH" -o "$D" --frames 1-10 --resume
[ $RC -eq 0 ] || fail "the run after a killed one exited $RC: $(cat "$T/err")"
for n in "${kept[@]}"; do
  [ -e "$D/$n" ] || fail "a temporary that may belong to a live run was removed: $n"
done
for n in "${gone[@]}"; do
  [ ! -e "$D/$n" ] || fail "a stale temporary was not removed by the next run: $n"
done
left=$(ls -A "$D" | grep '\.tmp-' | grep -vxF -f <(printf '%s\n' "${kept[@]}") || true)
[ -z "$left" ] || fail "temporaries left that nobody planted: $left"
# The names: .<name>.tmp-<16 hex node id>-<pid>-<8 hex>.
[ -n "$NODE" ] || fail "a run's temporary '$NODE_TMP' does not carry a node id (.<name>.tmp-<16 hex>-<pid>-<8 hex>)"
node1=$NODE
see_temporary "$T/probe2"
[ -z "$NODE_TMP" ] || [ "$NODE" = "$node1" ] || fail "two runs on this machine show two node ids: $node1 and $NODE"
echo "stale temporaries: this node's dead ones and other nodes' old ones removed; live ones kept"

# --- Two runs in different PID namespaces, both PID 1, writing one folder at once.
U=()
if [ "$(unshare --pid --fork sh -c 'echo $$' 2>/dev/null)" = 1 ]; then
  U=(unshare --pid --fork)
elif [ "$(unshare --user --map-root-user --pid --fork sh -c 'echo $$' 2>/dev/null)" = 1 ]; then
  U=(unshare --user --map-root-user --pid --fork)
fi
if [ ${#U[@]} -eq 0 ]; then
  echo "note: unshare --pid does not work here; the PID-namespace case is skipped"
  exit 0
fi
mkdir "$T/cleanobj" "$T/cleanpc2"
deform -o "$T/cleanobj" --frames 1-600 --threads 1
deform -o "$T/cleanpc2" --frames 1-600 --format pc2 --threads 1
for fmt in obj pc2; do
  range=1-600
  for trial in 1 2 3; do
    out="$T/ns-$fmt" && rm -rf "$out" && mkdir "$out"
    "${U[@]}" "$FCD" -q deform "$ANIM" "$MESH" -o "$out" --frames $range --format $fmt --threads 1 --chunk 1/2 2>"$T/err1" &
    p1=$!
    "${U[@]}" "$FCD" -q deform "$ANIM" "$MESH" -o "$out" --frames $range --format $fmt --threads 1 --chunk 2/2 2>"$T/err2" &
    p2=$!
    set +e; wait $p1; r1=$?; wait $p2; r2=$?; set -e
    [ $r1 -eq 0 ] && [ $r2 -eq 0 ] ||
      fail "$fmt trial $trial: two chunks in two PID namespaces (both PID 1) exited $r1 and $r2: $(cat "$T/err1" "$T/err2" | head -2)"
    no_temporaries "$out"
    diff -r "$T/clean$fmt" "$out" >/dev/null ||
      fail "$fmt trial $trial: two chunks in two PID namespaces: the folder differs from a clean run: $(diff -rq "$T/clean$fmt" "$out" | head -3)"
  done
done
echo "two runs in two PID namespaces (both PID 1) into one folder: both succeed, a clean run's folder"
