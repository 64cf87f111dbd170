#!/usr/bin/env bash
# fcdeform's benchmark: builds (release preset), makes the meshes and descriptions, runs
# fcdeform as a user would, Blender where it is installed, cat and dd on the same bytes, and
# prints the table of docs/benchmark.md.
#
#   bench/run.sh            ~30k and ~1M vertices (about 10 minutes with Blender)
#   bench/run.sh --quick    ~30k vertices, 12 frames (well under a minute without Blender)
#   options: --work DIR (scratch folder, default $TMPDIR/fcd-bench), --no-blender, --keep
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
QUICK=0
BLENDER=1
KEEP=0
WORK=${TMPDIR:-/tmp}/fcd-bench
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --no-blender) BLENDER=0 ;;
    --keep) KEEP=1 ;;
    --work) WORK=$2; shift ;;
    -h|--help) sed -n 2,9p "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

echo "== building (cmake --preset release)" >&2
(cd "$ROOT" && cmake --preset release >/dev/null && cmake --build --preset release -j2 --target fcdeform fcd_bench >/dev/null)
FCD=$ROOT/build/cli/fcdeform
FB=$ROOT/build/bench/fcd_bench
mkdir -p "$WORK"
cd "$WORK"
RES=$WORK/results.txt
: > "$RES"
put() { echo "$1 $2" >> "$RES"; }

# timed KEY CMD...: wall seconds, peak RSS (MB) and CPU seconds of CMD, recorded under KEY; the
# fastest of $REPEAT runs (short runs are repeated, so that one hiccup of a shared machine does
# not become the figure). Each run starts with no dirty pages, so that none pays for writing
# back another's bytes; CMD must not mind being run again.
REPEAT=1
timed() {
  local key=$1; shift
  local best="" k
  for ((k = 0; k < REPEAT; k++)); do
    sync
    if ! "$FB" time "$WORK/t.txt" -- "$@" > "$WORK/log.txt" 2>&1; then
      echo "run.sh: failed: $*" >&2; cat "$WORK/log.txt" >&2; exit 1
    fi
    read -r wall peak cpu < "$WORK/t.txt"
    if [ -z "$best" ] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$wall; best_peak=$peak; best_cpu=$cpu
    fi
  done
  put "$key.wall" "$best"; put "$key.peak" "$best_peak"; put "$key.cpu" "$best_cpu"
}
# bytes_in DIR [PATTERN]: the bytes of the files in DIR (whose names match PATTERN).
bytes_in() { find "$1" -type f -name "${2:-*}" -printf '%s\n' | awk '{s += $1} END {printf "%.0f\n", s}'; }
fresh() { rm -rf "$1"; mkdir -p "$1"; }

HAS_PC2=0; "$FCD" formats 2>/dev/null | grep -qw pc2 && HAS_PC2=1
HAS_THREADS=0; "$FCD" deform --help 2>/dev/null | grep -q -- --threads && HAS_THREADS=1
HAS_BLENDER=0
if [ $BLENDER = 1 ] && PATH=/usr/bin:/bin command -v blender >/dev/null; then HAS_BLENDER=1; fi
[ $HAS_BLENDER = 1 ] || echo "== Blender not installed (apt-get install -y blender): its rows are skipped" >&2
[ $HAS_PC2 = 1 ] || echo "== fcdeform has no PC2 writer yet: fcd_bench's PC2 stand-in is timed instead" >&2
[ $HAS_THREADS = 1 ] || echo "== fcdeform has no --threads yet: threads are compared on the kernel alone" >&2
put has_pc2 $HAS_PC2; put has_threads $HAS_THREADS; put has_blender $HAS_BLENDER
put load "$(cut -d' ' -f1 /proc/loadavg)"

if [ $QUICK = 1 ]; then MESHES="30k"; else MESHES="30k 1m"; fi
for m in $MESHES; do
  split=3; REPEAT=3
  [ "$m" = 1m ] && split=18 && REPEAT=1
  [ -s "spot$m.obj" ] || "$FB" mesh "$ROOT/testdata/meshes/spot.obj" $split "spot$m.obj" >/dev/null
  "$FB" anim light "spot$m.obj" "light$m.json"
  "$FB" anim heavy "spot$m.obj" "heavy$m.json"
  "$FB" anim lattice337 "spot$m.obj" "lattice337$m.json"
  "$FB" anim lattice16 "spot$m.obj" "lattice16$m.json"
  for kind in space stack2 stack3; do "$FB" anim $kind "spot$m.obj" "$kind$m.json"; done
  V=$(grep -c '^v ' "spot$m.obj"); put "$m.vertices" "$V"
  # Frames: all 48 where the bytes are small, every 4th (12 frames) for 1M-vertex OBJ (~200 MB each).
  if [ $QUICK = 1 ]; then OBJF="1-48x4"; OBJN=12; SEQN=12; else OBJF="1-48"; OBJN=48; SEQN=48; fi
  if [ "$m" = 1m ]; then OBJF="1-48x4"; OBJN=12; fi
  put "$m.obj.frames" $OBJN; put "$m.seq.frames" $SEQN
  echo "== $m: $V vertices" >&2

  # OBJ sequence; one frame alone gives the start-up cost (reading the mesh) to subtract.
  # fcdeform uses every core by default: the first runs are held to one thread.
  T1=(); [ $HAS_THREADS = 1 ] && T1=(--threads 1)
  fresh obj1; timed "$m.obj1" "$FCD" deform "light$m.json" "spot$m.obj" -o obj1 --frames 1 "${T1[@]}" --overwrite
  fresh obj; timed "$m.obj" "$FCD" deform "light$m.json" "spot$m.obj" -o obj --frames "$OBJF" "${T1[@]}" --overwrite
  put "$m.obj.bytes" "$(bytes_in obj)"
  if [ $HAS_THREADS = 1 ]; then
    fresh obj2; timed "$m.obj.t2" "$FCD" deform "light$m.json" "spot$m.obj" -o obj2 --frames "$OBJF" --threads 2 --overwrite
    cmp -s obj/spot$m.0045.obj obj2/spot$m.0045.obj || { echo "run.sh: --threads 2 changed the bytes" >&2; exit 1; }
    rm -rf obj2
  fi
  # The bytes alone: cat the sequence into one new file in the same folder (coreutils' cat
  # copies in the kernel, with copy_file_range), and the same bytes written from memory as
  # fcdeform writes them: with write(), 1 MB at a time, into a new file a frame.
  timed "$m.cat" sh -c "cat obj/*.obj > obj/all.cat"
  FRAMEBYTES=$(( $(bytes_in obj '*.obj') / OBJN ))
  timed "$m.ddobj" sh -c "for i in \$(seq $OBJN); do dd if=/dev/zero of=obj/dd\$i.bin bs=1M count=$FRAMEBYTES iflag=count_bytes status=none; done"
  rm -rf obj obj1

  # Point cache (PC2) against dd of as many bytes.
  for kind in light heavy; do
    for n in 1 $SEQN; do
      fresh pc2
      if [ $HAS_PC2 = 1 ]; then
        timed "$m.pc2.$kind.$n" "$FCD" deform "$kind$m.json" "spot$m.obj" -o pc2 --format pc2 --normals none --frames "1-$n" --threads 2 --overwrite
      else
        timed "$m.pc2.$kind.$n" "$FB" pc2 "$kind$m.json" "spot$m.obj" $n pc2/out.pc2
      fi
    done
  done
  put "$m.pc2.bytes" "$(bytes_in pc2)"
  timed "$m.dd" dd if=/dev/zero of=pc2/dd.bin bs=4M count="$(bytes_in pc2)" iflag=count_bytes
  rm -rf pc2

  # Evaluation alone (no writer): first pass (builds key tables) and steady state.
  for kind in light heavy space stack2 stack3; do
    for t in 1 2; do
      read -r _ first steady steady_cpu tables peak rss < <("$FB" eval "$kind$m.json" "spot$m.obj" $SEQN $t)
      put "$m.eval.$kind.t$t.first" "$first"; put "$m.eval.$kind.t$t.steady" "$steady"
      put "$m.eval.$kind.t$t.cpu" "$steady_cpu"; put "$m.eval.$kind.t$t.peak" "$peak"
      put "$m.eval.$kind.t$t.rss" "$rss"; put "$m.eval.$kind.t$t.tables" "$tables"
    done
  done

  # Lattices (issue 15): the light channels on a 3x3x7 and a 16^3 Bernstein lattice, per frame.
  for kind in lattice337 lattice16; do
    read -r _ first steady steady_cpu tables peak rss < <("$FB" eval "$kind$m.json" "spot$m.obj" $SEQN 1)
    put "$m.eval.$kind.t1.first" "$first"; put "$m.eval.$kind.t1.steady" "$steady"
    put "$m.eval.$kind.t1.cpu" "$steady_cpu"; put "$m.eval.$kind.t1.peak" "$peak"
  done

  if [ $HAS_BLENDER = 1 ]; then
    step=1; [ "$OBJN" = 12 ] && step=4
    for mode in export eval; do
      fresh blender
      timed "$m.blender.$mode.process" env PATH=/usr/bin:/bin blender -b --factory-startup \
        --python "$ROOT/bench/blender_deform.py" -- --mesh "spot$m.obj" --mode $mode \
        --first 1 --last 48 --step $step --out blender --result "$WORK/blender.json"
      python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print('$m.blender.$mode.per_frame', r['per_frame_s']); print('$m.blender.$mode.bytes', r['bytes']); print('$m.blender.$mode.frames', r['frames'])" "$WORK/blender.json" >> "$RES"
    done
    rm -rf blender
  fi
done

python3 "$ROOT/bench/report.py" "$RES" | tee "$WORK/table.md"
[ $KEEP = 1 ] || rm -f "$WORK"/spot1m.obj
