#!/usr/bin/env bash
# A storm of 30 SIGKILLs at random moments, spread over an OBJ, a PC2, an MDD and a glb job,
# each run after the first of a job being a --resume (itself killed in later rounds). After every
# run: only whole outputs (frame files, the final cache, the glb) are in the folder, and the run
# wrote no frame that was whole before it (per-frame files keep their inode; for a point cache,
# frames whose bytes in the .partial already equalled the clean run's are not written again).
# At the end every folder equals a clean run (diff -r). FCD_STORM_SEED=N replays a storm.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
seed=${FCD_STORM_SEED:-$(( $(date +%s) % 100000 ))}
RANDOM=$seed
echo "kill storm seed $seed (FCD_STORM_SEED=$seed replays it)"
read -r -a JOBS <<<"${FCD_STORM_JOBS:-obj pc2 mdd glb}"
declare -A RANGE=([obj]=1-300 [pc2]=1-400 [mdd]=1-400 [glb]=1-600)
declare -A DUR STARTED
args() { echo "--frames ${RANGE[$1]} --format $1 --threads 2"; }
for j in "${JOBS[@]}"; do
  mkdir -p "$T/clean/$j" "$T/out/$j"
  t0=$(now_ms)
  deform -o "$T/clean/$j" $(args $j)
  DUR[$j]=$(( $(now_ms) - t0 + 20 ))
  STARTED[$j]=0
done
echo "clean runs (ms): $(for j in "${JOBS[@]}"; do printf '%s %s ' $j "${DUR[$j]}"; done)"

# What is whole in a job's folder before a run, as frame numbers in $T/whole.
whole_before() {
  local j=$1 d="$T/out/$1"
  : >"$T/whole"
  case $j in
    obj) whole_frames "$d" "$T/clean/obj" >"$T/whole"
         inodes_of "$d" "$T/whole" >"$T/inodes.before" ;;
    pc2|mdd)
      if [ -e "$d/.spot.$j.partial" ]; then
        cache_frames "$d/.spot.$j.partial" "$T/clean/$j/spot.$j" $j 1 1 | awk '$1 == "good" {print $2}' >"$T/whole"
      elif [ -e "$d/spot.$j" ]; then
        cache_frames "$d/spot.$j" "$T/clean/$j/spot.$j" $j 1 1 | awk '$1 == "good" {print $2}' >"$T/whole"
      fi ;;
  esac
}
# Only whole outputs in a job's folder.
only_whole() {
  local j=$1 d="$T/out/$1" what=$2
  case $j in
    obj) [ "$(count_frames "$d")" -eq "$(whole_frames "$d" "$T/clean/obj" | wc -l)" ] ||
           fail "$what: a frame file that is not whole" ;;
    *) [ ! -e "$d/spot.$j" ] || cmp -s "$d/spot.$j" "$T/clean/$j/spot.$j" ||
         fail "$what: spot.$j is at its final name but differs from a clean run" ;;
  esac
}

kills=0 rounds=0 completed=0
while [ $kills -lt 30 ]; do
  rounds=$((rounds + 1))
  [ $rounds -le 200 ] || fail "200 rounds gave only $kills kills"
  j=${JOBS[$((RANDOM % ${#JOBS[@]}))]}
  flag=""
  [ "${STARTED[$j]}" -eq 1 ] && flag=--resume
  whole_before $j
  # A moment within what is left to do (a resume has less), plus its start.
  total=${RANGE[$j]#1-}
  left=$(( DUR[$j] * (total - $(wc -l <"$T/whole")) / total + 60 ))
  delay=$((RANDOM % left))
  "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/out/$j" $(args $j) $flag 2>"$T/log" &
  pid=$!
  sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
  kill -9 $pid 2>/dev/null || true
  set +e
  wait $pid 2>/dev/null
  rc=$?
  set -e
  what="round $rounds ($j ${flag:-first run}, killed after $delay ms)"
  STARTED[$j]=1
  written_frames "$T/log" >"$T/written"
  again=$(comm -12 <(sort "$T/whole") <(sort "$T/written") | wc -l)
  if [ "$again" -ne 0 ]; then
    { echo "--- $j folder after the run:"; ls -la "$T/out/$j"; tail -c 2000 "$T/log"
      for f in "$T/out/$j"/*.manifest.json "$T/out/$j"/.*.journal; do
        [ -e "$f" ] && { echo "--- $f"; head -c 1500 "$f"; echo; }; done; } >&2
  fi
  [ "$again" -eq 0 ] ||
    fail "$what: wrote $again frames that were whole before it (e.g. $(comm -12 <(sort "$T/whole") <(sort "$T/written") | sort -n | head -3 | tr '\n' ' '))"
  if [ $j = obj ]; then
    inodes_of "$T/out/obj" "$T/whole" >"$T/inodes.after"
    cmp -s "$T/inodes.before" "$T/inodes.after" || fail "$what: frames that were whole changed inode"
  fi
  only_whole $j "$what"
  if [ $rc -eq 137 ]; then
    kills=$((kills + 1))
  elif [ $rc -eq 0 ]; then
    # The job ended on its own: it must be the clean run; start it afresh for more kills.
    diff -r "$T/clean/$j" "$T/out/$j" >/dev/null ||
      fail "$what: ended (exit 0) with a folder that differs from a clean run: $(diff -rq "$T/clean/$j" "$T/out/$j" | head -3)"
    completed=$((completed + 1))
    rm -rf "$T/out/$j" && mkdir "$T/out/$j"
    STARTED[$j]=0
  else
    fail "$what: exit $rc: $(grep -v '"frame_' "$T/log" | head -3)"
  fi
done

# Every job finished by one --resume that is left alone.
for j in "${JOBS[@]}"; do
  whole_before $j
  set +e
  "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/out/$j" $(args $j) --resume 2>"$T/log"
  rc=$?
  set -e
  [ $rc -eq 0 ] || fail "$j: the final --resume exited $rc: $(grep -v '"frame_' "$T/log" | head -3)"
  written_frames "$T/log" >"$T/written"
  [ "$(comm -12 <(sort "$T/whole") <(sort "$T/written") | wc -l)" -eq 0 ] ||
    fail "$j: the final --resume wrote frames that were whole"
  no_temporaries "$T/out/$j"
  no_journal "$T/out/$j"
  diff -r "$T/clean/$j" "$T/out/$j" >/dev/null ||
    fail "$j: after the storm the folder differs from a clean run: $(diff -rq "$T/clean/$j" "$T/out/$j" | head -3)"
done
echo "kill storm: $kills SIGKILLs in $rounds rounds ($completed runs ended on their own); every folder identical to a clean run"
