#!/usr/bin/env bash
# Behaviours 13, 14 and 15 of the farm contract:
# - --threads 3 on a 2-core machine says nothing under -q; under --log-json every stderr line
#   is one JSON object (also for warnings and errors);
# - a mesh on stdin is held to the mesh file limit: /dev/zero on stdin exits 65 naming the
#   limit within seconds, nothing written;
# - the summary line names the files actually written, runs as "a .. b", separated by ", ";
#   an empty chunk warns ("empty") and writes nothing; an explicit default --name works like the
#   default; a negative frame with a per-frame name exits 2, while a point cache may start there.
source "$(dirname "$0")/lib.sh"
need python3
# Every line of file $1 is one JSON object (and there is at least one line).
all_json() {
  python3 - "$1" <<'PY'
import json, sys
lines = open(sys.argv[1], encoding='utf-8', errors='replace').read().split('\n')
if lines and lines[-1] == '': lines.pop()
if not lines: print('no line at all'); sys.exit(1)
for n, l in enumerate(lines, 1):
    try:
        if not isinstance(json.loads(l), dict): raise ValueError('not an object')
    except Exception as e:
        print('line %d is not a JSON object: %r' % (n, l[:120])); sys.exit(1)
PY
}

# --- 13: more threads than cores.
threads=$(( $(nproc) + 1 ))
mkdir "$T/q" "$T/j" "$T/big"
# TBB splits one frame's vertices only from 8192 vertices on (and printed its "number of
# workers is limited" warning then): a lone frame of a 100 x 100 grid.
python3 - "$T/grid.obj" <<'PY'
import sys
n = 100
with open(sys.argv[1], 'w') as f:
    for i in range(n):
        for j in range(n):
            f.write('v %d %d %g\n' % (i, j, ((i * j) % 7) * 0.1))
    for i in range(n - 1):
        for j in range(n - 1):
            a = i * n + j + 1
            f.write('f %d %d %d %d\n' % (a, a + 1, a + n + 1, a + n))
PY
run "$FCD" -q deform "$ANIM" "$T/grid.obj" -o "$T/big" --frames 7 --threads $threads
[ $RC -eq 0 ] || fail "one frame of 10000 vertices, --threads $threads: exit $RC"
[ ! -s "$T/err" ] || fail "-q, one frame of 10000 vertices split over --threads $threads ($(nproc) cores): stderr is not empty: $(head -3 "$T/err")"
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/q" --frames 1-48 --threads $threads
[ $RC -eq 0 ] || fail "--threads $threads: exit $RC"
[ ! -s "$T/err" ] || fail "-q with --threads $threads ($(nproc) cores): stderr is not empty: $(head -3 "$T/err")"
run "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/j" --frames 1-48 --threads $threads
[ $RC -eq 0 ] || fail "--log-json --threads $threads: exit $RC"
why=$(all_json "$T/err") || fail "--log-json --threads $threads: $why"
# Warnings (STL carries no shared vertices, no normals) and an error (exit 73), as JSON too.
mkdir "$T/stl"
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/stl" --frames 1-4 --format stl --threads $threads
[ ! -s "$T/err" ] || fail "-q, STL output: stderr is not empty: $(head -3 "$T/err")"
rm -rf "$T/stl" && mkdir "$T/stl"
run "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/stl" --frames 1-4 --format stl --threads $threads
why=$(all_json "$T/err") || fail "--log-json, STL output with warnings: $why"
run "$FCD" --log-json deform "$ANIM" "$MESH" -o "$T/j" --frames 1-48 --threads $threads
[ $RC -eq 73 ] || fail "--log-json, outputs exist: exit $RC, expected 73"
why=$(all_json "$T/err") || fail "--log-json, an error: $why"
echo "--threads $threads: quiet under -q, one JSON object a line under --log-json"

# --- 14: a mesh from stdin is held to the mesh file limit.
mkdir "$T/stdin"
# Address space held to 4 GiB (so the limit is 512 MiB and a binary without one fails fast).
# AddressSanitizer needs more address space than that, and without the cap the limit is an
# eighth of the machine (3 GiB here, 20 s of page faults): the release build's run covers it.
if grep -q __asan_init "$FCD"; then
  echo "note: stdin bound not checked under AddressSanitizer (it cannot run under ulimit -v)"
else
t0=$(now_ms)
set +e
( ulimit -v 4194304
  exec timeout 20 "$FCD" deform "$ANIM" - --input-format obj -o "$T/stdin" --frames 1 </dev/zero ) >/dev/null 2>"$T/err"
rc=$?
set -e
secs=$(( ($(now_ms) - t0) / 1000 ))
[ $rc -ne 124 ] || fail "/dev/zero as the mesh on stdin: still reading after 20 s (killed by timeout)"
[ $rc -eq 65 ] || fail "/dev/zero as the mesh on stdin: exit $rc, expected 65 ($(head -c 300 "$T/err"))"
grep -qi limit "$T/err" || fail "/dev/zero as the mesh on stdin: the message does not name the limit: $(head -c 300 "$T/err")"
[ $secs -le 10 ] || fail "/dev/zero as the mesh on stdin: took $secs s"
[ -z "$(ls -A "$T/stdin")" ] || fail "/dev/zero as the mesh on stdin: wrote $(ls -A "$T/stdin" | tr '\n' ' ')"
echo "/dev/zero on stdin: 65 naming the limit in $secs s"
fi

# --- 15a: the summary line names the files written.
mkdir "$T/sum"
out="$T/sum"
deform -o "$out" --frames 1-48
rm "$out/spot.0003.obj" "$out/spot.0005.obj"
summary=$("$FCD" deform "$ANIM" "$MESH" -o "$out" --frames 1-48 --resume 2>/dev/null)
want="wrote 2 frames (46 complete already) of 2930 vertices to $out: spot.0003.obj, spot.0005.obj"
[ "$summary" = "$want" ] || fail "summary line: '$summary', expected '$want'"
rm "$out"/spot.000[1-3].obj "$out/spot.0007.obj" "$out"/spot.001[0-2].obj "$out"/spot.00{40..48}.obj
summary=$("$FCD" deform "$ANIM" "$MESH" -o "$out" --frames 1-48 --resume 2>/dev/null)
want="wrote 16 frames (32 complete already) of 2930 vertices to $out: spot.0001.obj .. spot.0003.obj, spot.0007.obj, spot.0010.obj .. spot.0012.obj, spot.0040.obj .. spot.0048.obj"
[ "$summary" = "$want" ] || fail "summary line: '$summary', expected '$want'"
echo "summary lines name the files written"

# --- 15b: an empty chunk.
mkdir "$T/empty"
run "$FCD" deform "$ANIM" "$MESH" -o "$T/empty" --frames 1-24 --chunk 1/30
[ $RC -eq 0 ] || fail "--chunk 1/30 of 24 frames: exit $RC, expected 0"
grep -qi empty "$T/err" || fail "--chunk 1/30 of 24 frames: no warning saying 'empty' ($(cat "$T/err"))"
[ -z "$(ls -A "$T/empty")" ] || fail "--chunk 1/30 of 24 frames wrote: $(ls -A "$T/empty" | tr '\n' ' ')"
echo "an empty chunk: a warning, exit 0, nothing written"

# --- 15c: the default --name given explicitly.
mkdir "$T/dflt" "$T/expl" "$T/mix"
deform -o "$T/dflt" --frames 1-24
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/expl" --frames 1-24 --name "{stem}.{frame:04}.{ext}"
[ $RC -eq 0 ] || fail "--name '{stem}.{frame:04}.{ext}' given explicitly: exit $RC ($(cat "$T/err"))"
diff -r "$T/dflt" "$T/expl" >/dev/null || fail "--name '{stem}.{frame:04}.{ext}' differs from the default: $(diff -rq "$T/dflt" "$T/expl" | head -3)"
deform -o "$T/mix" --frames 1-24 --chunk 1/2
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/mix" --frames 1-24 --chunk 2/2 --name "{stem}.{frame:04}.{ext}"
[ $RC -eq 0 ] || fail "chunk 2/2 with the default --name given explicitly after chunk 1/2 without: exit $RC ($(cat "$T/err"))"
diff -r "$T/dflt" "$T/mix" >/dev/null || fail "chunks with and without the explicit default --name differ from one run"
echo "the default --name given explicitly: the same job"

# --- 15d: negative frames.
mkdir "$T/neg"
run "$FCD" deform "$ANIM" "$MESH" -o "$T/neg" --frames=-3
[ $RC -eq 2 ] || fail "--frames -3 with per-frame names: exit $RC, expected 2"
run "$FCD" deform "$ANIM" "$MESH" -o "$T/neg" --frames=-3-2
[ $RC -eq 2 ] || fail "--frames -3-2 with per-frame names: exit $RC, expected 2"
[ -z "$(ls -A "$T/neg")" ] || fail "negative per-frame names refused, but wrote: $(ls -A "$T/neg" | tr '\n' ' ')"
run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/neg" --frames=-3-5 --format pc2
[ $RC -eq 0 ] || fail "a PC2 from frame -3: exit $RC ($(cat "$T/err"))"
[ "$(stat -c %s "$T/neg/spot.pc2")" -eq $((32 + 9 * FRAME_BYTES)) ] || fail "a PC2 of frames -3..5 does not hold 9 frames"
echo "negative frames: refused with per-frame names, fine in a point cache"

# --- FCD_KERNEL holds a run to one kernel path: the same bytes on each; a bad name is exit 2.
for k in auto scalar sse2 avx2; do
  if [ $k = avx2 ] && ! grep -qw avx2 /proc/cpuinfo; then continue; fi
  mkdir "$T/kernel-$k"
  FCD_KERNEL=$k run "$FCD" -q deform "$ANIM" "$MESH" -o "$T/kernel-$k" --frames 1-12x3 --format pc2 --normals none
  [ $RC -eq 0 ] || fail "FCD_KERNEL=$k: exit $RC ($(cat "$T/err"))"
  cmp -s "$T/kernel-auto/spot.pc2" "$T/kernel-$k/spot.pc2" || fail "FCD_KERNEL=$k wrote other bytes"
done
FCD_KERNEL=fastest run "$FCD" deform "$ANIM" "$MESH" -o "$T/kernel-auto" --frames 1 --overwrite
[ $RC -eq 2 ] && grep -q "fastest" "$T/err" || fail "FCD_KERNEL=fastest: exit $RC ($(cat "$T/err"))"
echo "FCD_KERNEL: the same bytes on every path; an unknown one refused"
