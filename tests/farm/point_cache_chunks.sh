#!/usr/bin/env bash
# Point caches (PC2, MDD) filled by chunks, behaviours 4 and 5 of the farm contract:
# - 4 --overwrite chunks at once over a complete cache give the clean run's bytes, or some exit
#   non-zero with a message and a --resume of those completes the file; never a damaged file
#   after every chunk exited 0;
# - the 4 chunks one after another without flags: the file appears, under its name, only with
#   the last one, equal to a clean run; the manifest's complete.checksum is xxhsum -H1 of it;
# - --resume over a truncated, byte-flipped or foreign cache at the final name rewrites the bad
#   frames (only those, where the file says which) and ends byte-identical to a clean run.
source "$(dirname "$0")/lib.sh"
need python3 xxhsum
N=400
RANGE=1-$N
mkdir "$T/b"
python3 - "$ANIM" "$T/b/taper_twist.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d['channels'][0]['keys'][1]['curve']['values'][4] = 0.45
json.dump(d, open(sys.argv[2], 'w'), indent=2)
PY

for fmt in pc2 mdd; do
  clean="$T/clean-$fmt"
  mkdir "$clean" "$T/other-$fmt"
  deform -o "$clean" --frames $RANGE --format $fmt
  "$FCD" -q deform "$T/b/taper_twist.json" "$MESH" -o "$T/other-$fmt" --frames $RANGE --format $fmt
  ref="$clean/spot.$fmt"
  man="spot.$fmt.manifest.json"

  # --- 4 --overwrite chunks at once over a complete cache (5 times).
  for trial in 1 2 3 4 5; do
    out="$T/over-$fmt" && rm -rf "$out" && mkdir "$out"
    cp -a "$clean/." "$out/"
    pids=()
    for c in 1 2 3 4; do
      "$FCD" -q deform "$ANIM" "$MESH" -o "$out" --frames $RANGE --format $fmt --chunk $c/4 \
        --threads 1 --overwrite 2>"$T/err.$c" &
      pids+=($!)
    done
    failed=()
    for c in 1 2 3 4; do
      set +e; wait "${pids[$((c - 1))]}"; rc=$?; set -e
      if [ $rc -ne 0 ]; then
        [ -s "$T/err.$c" ] || fail "$fmt trial $trial: --overwrite chunk $c/4 exited $rc without a message"
        failed+=($c)
      fi
    done
    if [ ${#failed[@]} -eq 0 ]; then
      cmp "$out/spot.$fmt" "$ref" >/dev/null 2>&1 ||
        fail "$fmt trial $trial: 4 --overwrite chunks at once all exited 0 but spot.$fmt differs from a clean run ($(cmp "$out/spot.$fmt" "$ref" 2>&1 | head -1))"
    else
      for c in "${failed[@]}"; do
        run "$FCD" -q deform "$ANIM" "$MESH" -o "$out" --frames $RANGE --format $fmt --chunk $c/4 --resume
        [ $RC -eq 0 ] || fail "$fmt trial $trial: --resume of the failed chunk $c/4 exited $RC: $(cat "$T/err")"
      done
      cmp "$out/spot.$fmt" "$ref" >/dev/null 2>&1 ||
        fail "$fmt trial $trial: after --resume of the failed chunks (${failed[*]}) spot.$fmt differs from a clean run"
    fi
    [ ! -e "$out/.spot.$fmt.partial" ] || fail "$fmt trial $trial: .spot.$fmt.partial left beside the complete cache"
    no_temporaries "$out"
    no_journal "$out"
    manifest_agrees "$out" "$man" || fail "$fmt trial $trial: the manifest disagrees with the cache"
  done
  echo "$fmt: 4 --overwrite chunks at once over a complete cache: the clean bytes"

  # --- The 4 chunks one after another, without flags, into an empty folder.
  out="$T/seq-$fmt" && mkdir "$out"
  for c in 1 2 3 4; do
    run "$FCD" -q deform "$ANIM" "$MESH" -o "$out" --frames $RANGE --format $fmt --chunk $c/4
    [ $RC -eq 0 ] || fail "$fmt: chunk $c/4 after chunks 1..$((c - 1)) exited $RC: $(cat "$T/err")"
    if [ $c -lt 4 ]; then
      [ ! -e "$out/spot.$fmt" ] || fail "$fmt: spot.$fmt appeared after chunk $c/4, before the last chunk"
      [ -f "$out/.spot.$fmt.partial" ] || fail "$fmt: no .spot.$fmt.partial after chunk $c/4"
    fi
  done
  [ -f "$out/spot.$fmt" ] || fail "$fmt: no spot.$fmt after the 4 chunks"
  cmp "$out/spot.$fmt" "$ref" >/dev/null || fail "$fmt: 4 chunks one after another differ from a clean run"
  [ ! -e "$out/.spot.$fmt.partial" ] || fail "$fmt: .spot.$fmt.partial left after the last chunk"
  no_journal "$out"
  [ -f "$out/$man" ] || fail "$fmt: no $man beside spot.$fmt"
  [ "$(manifest_field "$out/$man" '["complete"]["checksum"]')" = "$(xxh "$out/spot.$fmt")" ] ||
    fail "$fmt: the manifest's complete.checksum is not xxhsum -H1 of spot.$fmt"
  [ "$(manifest_field "$out/$man" '["complete"]["file"]')" = "spot.$fmt" ] || fail "$fmt: complete.file is not spot.$fmt"
  manifest_agrees "$out" "$man" || fail "$fmt: the manifest disagrees with the cache"
  diff -r "$clean" "$out" >/dev/null || fail "$fmt: chunks one after another: the folder differs from a clean run: $(diff -rq "$clean" "$out" | head -3)"
  echo "$fmt: 4 chunks one after another: the cache appears with the last one, equal to a clean run"

  # --- --resume repairs a damaged cache at the final name.
  size=$(stat -c %s "$ref")
  for damage in truncated flipped foreign; do
    out="$T/rep-$fmt-$damage" && rm -rf "$out" && mkdir "$out"
    cp -a "$clean/." "$out/"
    case $damage in
      truncated) truncate -s $((size - (N / 2) * FRAME_BYTES - FRAME_BYTES / 2)) "$out/spot.$fmt" ;;
      flipped) flip_byte "$out/spot.$fmt" $((size - (N / 2) * FRAME_BYTES + 1000)) ;;
      foreign) cp "$T/other-$fmt/spot.$fmt" "$out/spot.$fmt" ;;
    esac
    cache_frames "$out/spot.$fmt" "$ref" $fmt 1 1 | awk '$1 == "bad" {print $2}' >"$T/bad"
    [ -s "$T/bad" ] || fail "test set-up: the $damage cache has no bad frame"
    set +e
    "$FCD" --log-json deform "$ANIM" "$MESH" -o "$out" --frames $RANGE --format $fmt --resume 2>"$T/log"
    rc=$?
    set -e
    [ $rc -eq 0 ] || fail "$fmt: --resume over a $damage cache exited $rc: $(grep -v '"frame_' "$T/log" | head -2)"
    written_frames "$T/log" >"$T/written"
    missed=$(comm -23 <(sort "$T/bad") <(sort "$T/written") | wc -l)
    [ "$missed" -eq 0 ] || fail "$fmt: --resume over a $damage cache did not rewrite $missed of the $(wc -l <"$T/bad") bad frames"
    if [ $damage != foreign ]; then
      extra=$(comm -13 <(sort "$T/bad") <(sort "$T/written") | wc -l)
      [ "$extra" -eq 0 ] || fail "$fmt: --resume over a $damage cache rewrote $extra frames that were whole"
    fi
    cmp "$out/spot.$fmt" "$ref" >/dev/null 2>&1 || fail "$fmt: --resume over a $damage cache: spot.$fmt differs from a clean run"
    no_journal "$out"
    no_temporaries "$out"
    diff -r "$clean" "$out" >/dev/null || fail "$fmt: --resume over a $damage cache: the folder differs from a clean run: $(diff -rq "$clean" "$out" | head -3)"
  done
  echo "$fmt: --resume repairs a truncated, a byte-flipped and a foreign cache"
done
