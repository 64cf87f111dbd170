# Shared set-up for the farm tests: $FCD (the binary), $DATA (testdata), a scratch dir $T.
set -euo pipefail
FCD="$1"
DATA="$2"
T="$(mktemp -d "${TMPDIR:-/tmp}/fcd-farm.XXXXXX")"
trap 'rm -rf "$T"' EXIT
ANIM="$DATA/anim/taper_twist.json"
MESH="$DATA/meshes/spot.obj"
FRAME_BYTES=$((2930 * 12))  # one frame of spot.obj in a point cache
# Time bounds are multiplied by SLOW: 3 for a binary built with AddressSanitizer.
SLOW=1
if grep -q __asan_init "$FCD" 2>/dev/null; then SLOW=3; fi
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
need() { for c; do command -v "$c" >/dev/null || skip "$c is not installed"; done; }
# No temporaries left in a folder.
no_temporaries() {
  local left
  left=$(ls -A "$1" | grep '\.tmp-' || true)
  [ -z "$left" ] || fail "temporaries left in $1: $(echo $left)"
}
# No journal left in a folder (a run that ended folds it into the manifest).
no_journal() {
  local left
  left=$(ls -A "$1" | grep '\.journal$' || true)
  [ -z "$left" ] || fail "journal left in $1 after the run ended: $(echo $left)"
}

# fcdeform deform of the test mesh and description, quiet.
deform() { "$FCD" -q deform "$ANIM" "$MESH" "$@"; }
# Runs a command without letting set -e end the script: exit status in RC, stdout in $T/out,
# stderr in $T/err.
run() { set +e; "$@" >"$T/out" 2>"$T/err"; RC=$?; set -e; }
xxh() { xxhsum -H1 "$1" 2>/dev/null | cut -d' ' -f1; }
ino() { stat -c %i "$1"; }
# Everything in a folder with inode, size, mtime and symlink target: equal before and after a
# run that must not have written anything.
snapshot() { (cd "$1" && find . -mindepth 1 -printf '%p %y %i %s %T@ %l\n' | LC_ALL=C sort); }
# Frame numbers of the frame_written events in a --log-json stderr file (one per line, sorted;
# a line cut short by SIGKILL is not an event).
written_frames() {
  { grep '^{.*"event":"frame_written".*}$' "$1" || true; } |
    sed -n 's/.*"frame":\(-\{0,1\}[0-9][0-9]*\).*/\1/p' | sort -n | uniq
}
# "hash name" of the per-frame files of a folder (spot.NNNN.ext), sorted by name.
frame_hashes() {
  (cd "$1" && ls | grep -E '^spot\.-?[0-9]+\.[a-z0-9]+$' | LC_ALL=C sort | xargs -r xxhsum -H1 2>/dev/null |
    awk '{print $1, $2}')
}
# Frame numbers of the per-frame files in $1 that are byte-identical to those in $2.
whole_frames() {
  awk 'NR == FNR {ref[$2] = $1; next} ref[$2] == $1 {split($2, p, "."); print p[2] + 0}' \
    <(frame_hashes "$2") <(frame_hashes "$1") | sort -n
}
# Frame numbers of a point cache ($1: the file being checked, $2: a clean run's file of the same
# job, $3: pc2 or mdd, $4: the first frame, $5: the step) whose bytes at their place equal the
# clean run's: "good" lines; the others: "bad" lines. "good F" / "bad F", one a line.
cache_frames() {
  python3 - "$@" <<'PY'
import sys
path, ref_path, fmt, start, step = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
ref = open(ref_path, 'rb').read()
try:
    data = open(path, 'rb').read()
except FileNotFoundError:
    data = b''
fb = 2930 * 12
if fmt == 'pc2':
    header, n = 32, (len(ref) - 32) // fb
else:
    n = int.from_bytes(ref[0:4], 'big')
    header = 8 + 4 * n
for i in range(n):
    a, b = header + i * fb, header + (i + 1) * fb
    ok = len(data) >= b and data[a:b] == ref[a:b] and data[:header] == ref[:header]
    print(('good' if ok else 'bad'), start + i * step)
PY
}
# Checks that a manifest vouches only for what is on disk: every frame entry's file (or, for a
# point cache, its bytes at "offset") has the size and XXH64 recorded, and "complete" names a
# file of that size and checksum. Prints what disagrees; returns 1 then.
manifest_agrees() {
  python3 - "$1" "$2" <<'PY'
import json, os, subprocess, sys, tempfile
folder, name = sys.argv[1], sys.argv[2]
m = json.load(open(os.path.join(folder, name)))
bad = []
def xxh(paths):
    if not paths: return {}
    out = subprocess.run(['xxhsum', '-H1'] + paths, capture_output=True, text=True, check=True).stdout
    return {l.split()[1]: l.split()[0] for l in out.splitlines()}
if m.get('fcdeform_manifest') != 1: bad.append('not a version 1 manifest')
with tempfile.TemporaryDirectory() as tmp:
    whole, pieces = {}, {}
    for e in m.get('frames', []):
        p = os.path.join(folder, e['file'])
        if os.path.islink(p) or not os.path.isfile(p):
            bad.append('frame %d: %s is not a regular file' % (e['frame'], e['file'])); continue
        if 'offset' in e:
            with open(p, 'rb') as f:
                f.seek(e['offset']); piece = f.read(e['bytes'])
            if len(piece) != e['bytes']:
                bad.append('frame %d: %s ends before offset %d + %d' % (e['frame'], e['file'], e['offset'], e['bytes'])); continue
            q = os.path.join(tmp, str(len(pieces)))
            open(q, 'wb').write(piece); pieces[q] = e
        else:
            if os.path.getsize(p) != e['bytes']:
                bad.append('frame %d: %s has %d bytes, the manifest says %d' % (e['frame'], e['file'], os.path.getsize(p), e['bytes']))
            whole[p] = e
    sums = xxh(list(whole) + list(pieces))
    for p, e in list(whole.items()) + list(pieces.items()):
        if sums.get(p) != e['checksum']:
            bad.append('frame %d: %s checksum %s, the manifest says %s' % (e['frame'], e['file'], sums.get(p), e['checksum']))
c = m.get('complete')
if c is not None:
    p = os.path.join(folder, c['file'])
    if os.path.islink(p) or not os.path.isfile(p):
        bad.append('complete: %s is not a regular file' % c['file'])
    else:
        if os.path.getsize(p) != c['bytes']: bad.append('complete: %s has %d bytes, the manifest says %d' % (c['file'], os.path.getsize(p), c['bytes']))
        s = xxh([p]).get(p)
        if s != c['checksum']: bad.append('complete: xxhsum -H1 %s = %s, the manifest says %s' % (c['file'], s, c['checksum']))
for b in bad[:10]: print(name + ': ' + b)
sys.exit(1 if bad else 0)
PY
}
# A JSON field of a manifest, e.g. manifest_field F '["animation"]["checksum"]'.
manifest_field() { python3 -c "import json,sys; v=json.load(open(sys.argv[1]))$2; print(json.dumps(v) if isinstance(v,(dict,list)) else v)" "$1"; }
# Polls every 10 ms until the shell condition $1 holds, at most $2 seconds; 1 if it never did.
wait_for() {
  local cond="$1" secs="$2" i
  for ((i = 0; i < secs * 100; i++)); do
    eval "$cond" && return 0
    sleep 0.01
  done
  return 1
}
# Number of per-frame files (spot.NNNN.ext) in a folder.
count_frames() { ls "$1" | grep -cE '^spot\.-?[0-9]+\.[a-z0-9]+$' || true; }
# Flips the lowest bit of the byte at offset $2 of file $1 (size and name stay).
flip_byte() { python3 -c "import sys; f=open(sys.argv[1],'r+b'); f.seek(int(sys.argv[2])); b=f.read(1); f.seek(int(sys.argv[2])); f.write(bytes([b[0]^1]))" "$1" "$2"; }
# "frame inode" of the per-frame files of folder $1 whose frame numbers are listed in file $2.
inodes_of() {
  awk 'NR == FNR {want[$1] = 1; next} {split($1, p, "."); if ((p[2] + 0) in want) print p[2] + 0, $2}' "$2" \
    <(cd "$1" && ls | grep -E '^spot\.-?[0-9]+\.[a-z0-9]+$' | xargs -r stat -c '%n %i') | sort -n
}
# Sees a run's temporary: runs a long job into the scratch folder $1, stopping it now and then
# until a temporary is in the folder, then kills it (SIGKILL: the temporary stays, a stale one of
# a dead process). Sets NODE_TMP to the temporary's name (empty: none seen) and NODE to the node
# id in it (16 hex digits; empty if the name has none).
see_temporary() {
  local d=$1 pid i
  NODE_TMP="" NODE=""
  mkdir -p "$d"
  "$FCD" -q deform "$ANIM" "$MESH" -o "$d" --frames 1-3000 --threads 1 >/dev/null 2>&1 &
  pid=$!
  for ((i = 0; i < 300; i++)); do
    sleep 0.005
    kill -STOP $pid 2>/dev/null || break
    NODE_TMP=$(ls -A "$d" | grep -m1 '\.tmp-' || true)
    [ -n "$NODE_TMP" ] && break
    kill -CONT $pid
  done
  kill -9 $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
  NODE=$(echo "$NODE_TMP" | sed -n 's/.*\.tmp-\([0-9a-f]\{16\}\)-[0-9]\{1,\}-[0-9a-f]\{8\}$/\1/p')
}
now_ms() { echo $(( $(date +%s%N) / 1000000 )); }
