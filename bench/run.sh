#!/usr/bin/env bash
# fcdeform's benchmark: builds (release preset), makes the meshes and descriptions, runs
# fcdeform as a user would, Blender where it is installed, cat and dd on the same bytes, and
# prints the table and the targets of docs/benchmark.md, each with min, median and met/missed.
#
#   bench/run.sh            ~30k, ~575k, ~1M and ~10M vertices, 3 rounds (about 40 minutes with Blender)
#   bench/run.sh --quick    ~30k vertices, 3 rounds (a few minutes without Blender)
#   options: --work DIR (scratch folder, default $TMPDIR/fcd-bench), --rounds N (default 3),
#            --no-blender, --no-10m, --keep (keep the generated meshes)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
QUICK=0
BLENDER=1
BIG=1
KEEP=0
ROUNDS=3
WORK=${TMPDIR:-/tmp}/fcd-bench
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --no-blender) BLENDER=0 ;;
    --no-10m) BIG=0 ;;
    --keep) KEEP=1 ;;
    --rounds) ROUNDS=$2; shift ;;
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
dirty_kb() { awk '/^(Dirty|Writeback):/ {s += $2} END {print s + 0}' /proc/meminfo; }

# timed KEY CMD...: one run of CMD in round $R: wall seconds, peak RSS (MB), CPU seconds and the
# dirty plus writeback kB at its start, recorded as KEY#R.wall and so on. Each run starts after
# a sync, so that none pays for writing back another's bytes; the rounds interleave the runs
# being compared (A B A B ...), and report.py takes the minimum and the median over them.
R=1
timed() {
  local key=$1; shift
  sync
  local dirty; dirty=$(dirty_kb)
  if ! "$FB" time "$WORK/t.txt" -- "$@" > "$WORK/log.txt" 2>&1; then
    echo "run.sh: failed: $*" >&2; cat "$WORK/log.txt" >&2; exit 1
  fi
  read -r wall peak cpu < "$WORK/t.txt"
  put "$key#$R.wall" "$wall"; put "$key#$R.peak" "$peak"; put "$key#$R.cpu" "$cpu"
  put "$key#$R.dirty" "$dirty"
}
# evaluated KEY ANIM MESH FRAMES THREADS [EXTRA]: fcd_bench eval's figures, in round $R.
evaluated() {
  local key=$1; shift
  read -r _ first steady steady_cpu tables peak rss < <("$FB" eval "$@")
  put "$key#$R.first" "$first"; put "$key#$R.steady" "$steady"; put "$key#$R.cpu" "$steady_cpu"
  put "$key#$R.peak" "$peak"; put "$key#$R.rss" "$rss"; put "$key#$R.tables" "$tables"
}
# bytes_in DIR [PATTERN]: the bytes of the files in DIR (whose names match PATTERN).
bytes_in() { find "$1" -type f -name "${2:-*}" -printf '%s\n' | awk '{s += $1} END {printf "%.0f\n", s}'; }
fresh() { rm -rf "$1"; mkdir -p "$1"; }

HAS_BLENDER=0
if [ $BLENDER = 1 ] && PATH=/usr/bin:/bin command -v blender >/dev/null; then HAS_BLENDER=1; fi
[ $HAS_BLENDER = 1 ] || echo "== Blender not installed (apt-get install -y blender): its rows are skipped" >&2
# The option that makes a finished point cache survive a machine crash (fsync), where there is one.
SYNC=""
for opt in --sync --durable; do
  "$FCD" deform --help 2>/dev/null | grep -q -- "$opt\b" && SYNC=$opt && break
done
# Kernel paths fcd_bench eval can be held to (scalar, sse2, avx2), where it can.
PATHS=$("$FB" kernels 2>/dev/null | tr '\n' ' ' || true)
put has_blender $HAS_BLENDER; put rounds "$ROUNDS"; put sync_option "${SYNC:-none}"
put kernels "${PATHS:-none}"
put load "$(cut -d' ' -f1 /proc/loadavg)"; put dirty_start "$(dirty_kb)"
put cpu "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//; s/ /_/g')"

# Meshes: spot split n x n (fcd_bench mesh): 30k (n 3), 575k (n 14, positions and faces only:
# the size and make of issue 17's 556k-vertex bunny), 1m (n 18), 10m (n 58, the scale test: one
# round). All but 575k carry v, vt, vn and f v/vt/vn, as Blender's export does.
if [ $QUICK = 1 ]; then MESHES="30k"; else MESHES="30k 575k 1m"; [ $BIG = 1 ] && MESHES="$MESHES 10m"; fi
split_of() { case $1 in 30k) echo 3 ;; 575k) echo 14 ;; 1m) echo 18 ;; 10m) echo 58 ;; esac; }
for m in $MESHES; do
  # 575k stands for issue 17's bunny, a scan: positions and triangles only (43 MB of OBJ).
  plain=(); [ "$m" = 575k ] && plain=(plain)
  [ -s "spot$m.obj" ] || "$FB" mesh "$ROOT/testdata/meshes/spot.obj" "$(split_of $m)" "spot$m.obj" "${plain[@]}" >/dev/null
  for kind in light heavy heavy_unique lattice337 lattice16 space stack2 stack3; do
    "$FB" anim $kind "spot$m.obj" "$kind$m.json"
  done
  V=$(grep -c '^v ' "spot$m.obj"); put "$m.vertices" "$V"
  put "$m.obj.size" "$(stat -c %s "spot$m.obj")"
  if [ "$m" != 10m ]; then
    [ -s "spot$m.ply" ] || { fresh plyout; "$FCD" deform "light$m.json" "spot$m.obj" -o plyout --frames 1 --format ply --name "spot$m.{ext}" --no-manifest >/dev/null; mv "plyout/spot$m.ply" .; rm -rf plyout; }
    put "$m.ply.size" "$(stat -c %s "spot$m.ply")"
  fi
done

# One round of every run, for mesh $1; the comparisons run side by side (A B A B ...).
round() {
  local m=$1 OBJF OBJN SEQN=48
  OBJF="1-48"; OBJN=48
  case $m in 575k) OBJF="1-12"; OBJN=12 ;; 1m) OBJF="1-48x4"; OBJN=12 ;; 10m) OBJF="1-12"; OBJN=12; SEQN=12 ;; esac
  [ $QUICK = 1 ] && SEQN=12
  put "$m.obj.frames" $OBJN; put "$m.seq.frames" $SEQN

  # Reading: fcdeform info reads and checks the mesh (every index, every number) and exits.
  timed "$m.info.obj" "$FCD" info "spot$m.obj"
  [ -s "spot$m.ply" ] && timed "$m.info.ply" "$FCD" info "spot$m.ply"

  if [ "$m" != 10m ]; then
    # OBJ sequence; one frame alone gives the start-up cost to subtract.
    fresh obj1; timed "$m.obj1" "$FCD" deform "light$m.json" "spot$m.obj" -o obj1 --frames 1 --threads 1 --overwrite
    fresh obj; timed "$m.obj" "$FCD" deform "light$m.json" "spot$m.obj" -o obj --frames "$OBJF" --threads 1 --overwrite
    put "$m.obj.bytes" "$(bytes_in obj '*.obj')"
    fresh obj21; timed "$m.obj1.t2" "$FCD" deform "light$m.json" "spot$m.obj" -o obj21 --frames 1 --threads 2 --overwrite
    fresh obj2; timed "$m.obj.t2" "$FCD" deform "light$m.json" "spot$m.obj" -o obj2 --frames "$OBJF" --threads 2 --overwrite
    for f in obj/*.obj; do cmp -s "$f" "obj2/${f#obj/}" || { echo "run.sh: --threads 2 changed $f" >&2; exit 1; }; done
    rm -rf obj2 obj21
    # The bytes alone: cat the sequence into one new file (the kernel copies), and the same
    # bytes written from memory as fcdeform writes them, with write(), into a new file a frame.
    timed "$m.cat" sh -c "cat obj/*.obj > obj/all.cat"
    local framebytes=$(( $(bytes_in obj '*.obj') / OBJN ))
    timed "$m.ddobj" sh -c "for i in \$(seq $OBJN); do dd if=/dev/zero of=obj/dd\$i.bin bs=1M count=$framebytes iflag=count_bytes status=none; done"
    rm -rf obj obj1
  fi

  # Point caches: PC2 (light, heavy with shared and with unique abscissas; synced), MDD, and dd
  # of as many bytes in the same folder.
  local kinds="light heavy heavy_unique"; [ "$m" = 10m ] && kinds=light
  for kind in $kinds; do
    for n in 1 $SEQN; do
      fresh pc2; timed "$m.pc2.$kind.$n" "$FCD" deform "$kind$m.json" "spot$m.obj" -o pc2 --format pc2 --normals none --frames "1-$n" --threads 2 --overwrite
    done
    [ "$kind" = light ] && put "$m.pc2.bytes" "$(bytes_in pc2 '*.pc2')"
    [ "$kind" = light ] && timed "$m.dd" dd if=/dev/zero of=pc2/dd.bin bs=4M count="$(bytes_in pc2 '*.pc2')" iflag=count_bytes status=none
  done
  if [ "$m" != 10m ]; then
    for n in 1 $SEQN; do
      fresh mdd; timed "$m.mdd.light.$n" "$FCD" deform "light$m.json" "spot$m.obj" -o mdd --format mdd --normals none --frames "1-$n" --threads 2 --overwrite
    done
    if [ -n "$SYNC" ]; then
      for n in 1 $SEQN; do
        fresh pc2; timed "$m.pc2sync.light.$n" "$FCD" deform "light$m.json" "spot$m.obj" -o pc2 --format pc2 --normals none --frames "1-$n" --threads 2 --overwrite "$SYNC"
      done
    fi
    rm -rf pc2 mdd
  fi
  rm -rf pc2

  # Evaluation alone (no writer): first pass (builds key tables) and steady state.
  if [ "$m" != 10m ]; then
    for kind in light heavy; do
      for t in 1 2; do evaluated "$m.eval.$kind.t$t" "$kind$m.json" "spot$m.obj" $SEQN $t; done
    done
    for p in $PATHS; do
      for t in 1 2; do evaluated "$m.eval.light.t$t.$p" "light$m.json" "spot$m.obj" $SEQN $t "kernel=$p"; done
    done
    for kind in space stack2 stack3 lattice337 lattice16; do
      evaluated "$m.eval.$kind.t1" "$kind$m.json" "spot$m.obj" $SEQN 1
    done
  fi

  if [ $HAS_BLENDER = 1 ] && [ "$m" != 10m ]; then
    local step=1 last=48
    [ "$m" = 1m ] && step=4
    [ "$m" = 575k ] && last=12
    for mode in export eval; do
      fresh blender
      timed "$m.blender.$mode.process" env PATH=/usr/bin:/bin blender -b --factory-startup \
        --python "$ROOT/bench/blender_deform.py" -- --mesh "spot$m.obj" --mode $mode \
        --first 1 --last $last --step $step --out blender --result "$WORK/blender.json"
      python3 -c "import json,sys; r=json.load(open(sys.argv[1])); k=sys.argv[2]; print(k + '.per_frame', r['per_frame_s']); print(k + '.frames', r['frames'])" "$WORK/blender.json" "$m.blender.$mode#$R" >> "$RES"
    done
    rm -rf blender
  fi
}

for ((R = 1; R <= ROUNDS; R++)); do
  for m in $MESHES; do
    # The 10M-vertex scale test runs once: it takes minutes and is not a comparison.
    [ "$m" = 10m ] && [ $R -gt 1 ] && continue
    echo "== round $R of $ROUNDS: $m" >&2
    round "$m"
  done
done

python3 "$ROOT/bench/report.py" "$RES" | tee "$WORK/table.md"
[ $KEEP = 1 ] || rm -f "$WORK"/spot575k.* "$WORK"/spot1m.* "$WORK"/spot10m.*
