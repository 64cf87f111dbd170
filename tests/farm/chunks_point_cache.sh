#!/usr/bin/env bash
# Whole-sequence point caches (PC2, MDD) by chunks: 4 chunks at once fill one file, which
# appears under its name only when complete and equals, with its manifest, one whole run.
source "$(dirname "$0")/lib.sh"
command -v parallel >/dev/null || skip "GNU parallel is not installed"
need python3 xxhsum
RANGE=1-96
for fmt in pc2 mdd; do
  mkdir "$T/whole-$fmt" "$T/chunks-$fmt"
  "$FCD" -q deform "$ANIM" "$MESH" -o "$T/whole-$fmt" --frames $RANGE --format $fmt
  # Three chunks first: the file must not appear under its final name yet.
  parallel --halt now,fail=1 "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks-$fmt" --frames $RANGE \
    --format $fmt --chunk {}/4 --threads 1 ::: 1 2 4
  [ ! -e "$T/chunks-$fmt/spot.$fmt" ] || fail "$fmt: the file appeared before every chunk was in"
  "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks-$fmt" --frames $RANGE --format $fmt --chunk 3/4
  diff -r "$T/whole-$fmt" "$T/chunks-$fmt" || fail "$fmt: chunks differ from one whole run"
  # All four at once, into a fresh folder.
  rm -rf "$T/chunks-$fmt" && mkdir "$T/chunks-$fmt"
  parallel --halt now,fail=1 "$FCD" -q deform "$ANIM" "$MESH" -o "$T/chunks-$fmt" --frames $RANGE \
    --format $fmt --chunk {}/4 --threads 1 ::: 1 2 3 4
  diff -r "$T/whole-$fmt" "$T/chunks-$fmt" || fail "$fmt: concurrent chunks differ from one whole run"
  no_journal "$T/chunks-$fmt"
  # The manifest beside the cache vouches for the whole file: complete.checksum = xxhsum -H1.
  m=$(ls "$T/chunks-$fmt"/spot*.manifest.json | head -1)
  sum=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("complete", {}).get("checksum", "none"))' "$m")
  [ "$sum" = "$(xxh "$T/chunks-$fmt/spot.$fmt")" ] ||
    fail "$fmt: the manifest's complete.checksum ($sum) is not xxhsum -H1 of spot.$fmt ($(xxh "$T/chunks-$fmt/spot.$fmt"))"
  "$FCD" compare "$T/whole-$fmt/spot.$fmt" "$T/chunks-$fmt/spot.$fmt" >/dev/null ||
    fail "$fmt: compare says the caches differ"
done
echo "point caches by 4 concurrent chunks: identical to one whole run"
