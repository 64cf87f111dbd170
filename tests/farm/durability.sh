#!/usr/bin/env bash
# When bytes are flushed to disk (docs/robustness.md, "When data is on disk"), seen through an
# LD_PRELOAD spy ($3, tests/farm/sync_spy.cpp) that logs every fsync, fdatasync, syncfs, sync,
# sync_file_range and pwrite with its file:
# - by default a point cache's data is never flushed (a kill does not need it; the checksums
#   catch what a power loss takes): no flush of the partial file nor of the final one, by a
#   whole run or by the chunk that completes the file;
# - its bytes go out in one pwrite per frame (and one for the header), at the frame's place;
# - --durable flushes the file before it gets its name, then the folder, for a whole run and
#   for the chunk that completes it; a glb with --durable is flushed before its rename too;
# - the bytes are the same with or without --durable, with or without chunks.
source "$(dirname "$0")/lib.sh"
SPY="$3"
[ -f "$SPY" ] || fail "no spy library at $SPY"
if [ "$SLOW" != 1 ]; then skip "the spy is not preloaded into a sanitized binary"; fi
need xxhsum
N=12

# Runs fcdeform with the spy; its log in $T/log (emptied first).
spied() { : >"$T/log"; FCD_SYNC_LOG="$T/log" LD_PRELOAD="$SPY" "$FCD" -q deform "$ANIM" "$MESH" "$@"; }
# Log lines of flushing calls whose path ends in $1.
flushes_of() { grep -E "^(fsync|fdatasync|syncfs|sync_file_range) " "$T/log" | grep -E " .*$1\$" || true; }
whole_fs_flushes() { grep -E "^(syncfs|sync) " "$T/log" || true; }

for fmt in pc2 mdd; do
  ref="$T/ref-$fmt" && mkdir "$ref"
  deform -o "$ref" --frames 1-$N --format $fmt --threads 2
  header=$(( $(stat -c %s "$ref/spot.$fmt") - N * FRAME_BYTES ))

  # --- default: no flush of the cache's data.
  out="$T/default-$fmt" && mkdir "$out"
  spied -o "$out" --frames 1-$N --format $fmt --threads 2
  grep -q "^pwrite " "$T/log" || fail "$fmt: the spy saw no pwrite (is it preloaded?)"
  [ -z "$(flushes_of "spot.$fmt.partial")$(flushes_of "/spot.$fmt")" ] ||
    fail "$fmt: the default run flushed the point cache: $(grep -v "^pwrite" "$T/log")"
  [ -z "$(whole_fs_flushes)" ] || fail "$fmt: the default run flushed the file system"
  cmp -s "$out/spot.$fmt" "$ref/spot.$fmt" || fail "$fmt: spied run's bytes differ"

  # --- one pwrite per frame and one for the header, each whole.
  writes=$(grep -E "^pwrite [0-9]+ .*/\.spot\.$fmt\.partial$" "$T/log" | cut -d' ' -f2 | sort -n | uniq -c |
    awk '{printf "%s:%s ", $2, $1}')
  [ "$writes" = "$header:1 $FRAME_BYTES:$N " ] ||
    fail "$fmt: pwrites to the cache (size:count) are '$writes', expected '$header:1 $FRAME_BYTES:$N '"

  # --- default chunks, the last completing the file: no flush either.
  out="$T/chunks-$fmt" && mkdir "$out"
  for c in 1 3 2; do
    spied -o "$out" --frames 1-$N --format $fmt --chunk $c/3
    [ -z "$(flushes_of "spot.$fmt.partial")$(flushes_of "/spot.$fmt")$(whole_fs_flushes)" ] ||
      fail "$fmt: chunk $c/3 flushed the cache: $(grep -v pwrite "$T/log")"
  done
  [ -f "$out/spot.$fmt" ] || fail "$fmt: the chunks did not complete the file"
  cmp -s "$out/spot.$fmt" "$ref/spot.$fmt" || fail "$fmt: chunks' bytes differ"

  # --- --durable: the file is flushed under its partial name, then the folder.
  for how in whole chunks; do
    out="$T/durable-$how-$fmt" && mkdir "$out" && out=$(realpath "$out")
    if [ $how = whole ]; then
      spied -o "$out" --frames 1-$N --format $fmt --threads 2 --durable
    else
      spied -o "$out" --frames 1-$N --format $fmt --chunk 2/2 --durable
      [ -z "$(flushes_of "spot.$fmt.partial")" ] || fail "$fmt: an unfinished --durable chunk flushed"
      spied -o "$out" --frames 1-$N --format $fmt --chunk 1/2 --durable
    fi
    flushed=$(grep -nE "^fsync 0 .*/\.spot\.$fmt\.partial$" "$T/log" | cut -d: -f1 | head -1)
    [ -n "$flushed" ] || fail "$fmt ($how): --durable did not fsync the cache: $(grep -v pwrite "$T/log")"
    tail -n +"$flushed" "$T/log" | grep -qE "^fsync 0 $out\$" ||
      fail "$fmt ($how): --durable did not fsync the folder after the cache"
    cmp -s "$out/spot.$fmt" "$ref/spot.$fmt" || fail "$fmt ($how): --durable bytes differ"
  done
done

# --- a glb with --durable is flushed under its temporary name before the rename.
out="$T/glb" && mkdir "$out" && out=$(realpath "$out")
spied -o "$out" --frames 1-3 --format glb
[ -z "$(flushes_of "/spot.glb")$(grep -E "^fsync 0 $out/\.spot\.glb\.tmp-" "$T/log")" ] ||
  fail "glb: the default run flushed it"
spied -o "$out" --frames 1-3 --format glb --durable --overwrite
grep -qE "^fsync 0 $out/\.spot\.glb\.tmp-" "$T/log" ||
  fail "glb: --durable did not fsync it: $(grep -v pwrite "$T/log")"
# --- per-frame files: no flush by default; with --durable the file system is written back at the
# end (syncfs), after every frame and the manifest.
out="$T/seq" && mkdir "$out"
spied -o "$out" --frames 1-3 --format obj
[ -z "$(whole_fs_flushes)$(flushes_of "[0-9]\.obj")" ] || fail "obj: the default run flushed: $(grep -v pwrite "$T/log")"
spied -o "$out" --frames 1-3 --format obj --durable --overwrite
[ -n "$(whole_fs_flushes)" ] || fail "obj: --durable did not write the file system back"
echo "durability: ok"
