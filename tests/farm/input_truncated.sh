#!/usr/bin/env bash
# Mesh files are read through a read-only mapping. Another process truncating one in place while
# it is read makes the kernel raise SIGBUS: fcdeform must then say so on one line and exit 66,
# never die by the signal, and leave no output. Real truncations at random moments of a read
# (the result depends on the moment: read before, 0; cut text, 65; cut pages, 66), then the
# handler itself, deterministically, on a run blocked reading stdin.
source "$(dirname "$0")/lib.sh"
need python3 truncate
big="$T/big.obj"
python3 - "$big" <<'PY'
import sys
n = 700  # a 700 x 700 grid: 490,000 vertices, about 40 MB of text
with open(sys.argv[1], "w") as f:
    for j in range(n):
        f.write("".join(f"v {i / n:.6f} {j / n:.6f} {((i * j) % 97) / 97:.6f}\n" for i in range(n)))
    for j in range(n - 1):
        f.write("".join(f"f {j * n + i + 1} {j * n + i + 2} {(j + 1) * n + i + 1}\n" for i in range(n - 1)))
PY
cp "$big" "$T/pristine.obj"
saw66=0
for k in $(seq 1 16); do
  cp "$T/pristine.obj" "$big"
  out="$T/out$k" && mkdir "$out"
  if [ $((k % 2)) = 0 ]; then
    "$FCD" -q deform "$ANIM" "$big" -o "$out" --frames 1 2>"$T/err" &
  else
    "$FCD" info "$big" >/dev/null 2>"$T/err" &
  fi
  pid=$!
  sleep "0.$(printf '%03d' $(( (k * 37) % 400 )))"
  truncate -s 4096 "$big"
  set +e; wait $pid; RC=$?; set -e
  [ $RC -lt 128 ] || fail "run $k: died by signal $((RC - 128)): $(cat "$T/err")"
  case $RC in
    0) ;;
    65) ;;
    66) saw66=1
        grep -q "could not be read while it was mapped (SIGBUS): another process truncated it" "$T/err" || fail "run $k: exit 66 without the line: $(cat "$T/err")" ;;
    *) fail "run $k: exit $RC: $(cat "$T/err")" ;;
  esac
  [ $RC = 0 ] || [ -z "$(ls -A "$out")" ] || fail "run $k: exit $RC left $(ls -A "$out")"
done
echo "16 truncations while reading: no death by signal (SIGBUS caught at least once: $saw66)"

# The handler, deterministically: a run waiting for its mesh on stdin gets SIGBUS.
mkdir "$T/stdin"
(sleep 30 | "$FCD" -q deform "$ANIM" - --input-format obj -o "$T/stdin" 2>"$T/err") &
sub=$!
# Signalled once it waits in read(0, ...) (/proc/PID/syscall: "0 0x0 ..."), which it does only
# after installing its handler: a fixed half second was not always enough on a loaded machine,
# and the SigCgt mask is no sign either (AddressSanitizer catches SIGBUS from its start-up on).
pid=""
for _ in $(seq 400); do
  pid=$(pgrep -f -- "-o $T/stdin" | head -1)
  if [ -n "$pid" ]; then
    if ! sc=$(cat "/proc/$pid/syscall" 2>/dev/null); then
      sleep 1  # no syscall file here (a restricted /proc): wait as before, longer
      break
    fi
    case "$sc" in "0 0x0 "*) break ;; esac
  fi
  pid=""
  sleep 0.05
done
[ -n "$pid" ] || fail "the run reading stdin did not start reading it"
kill -BUS "$pid"
set +e; wait $sub; RC=$?; set -e
pkill -f "sleep 30" 2>/dev/null || true
[ $RC -eq 66 ] || fail "SIGBUS: exit $RC, expected 66: $(cat "$T/err")"
[ "$(wc -l < "$T/err")" -eq 1 ] && grep -q "^fcdeform: error: an input file could not be read while it was mapped" "$T/err" ||
  fail "SIGBUS: stderr is not the one line: $(cat "$T/err")"
[ -z "$(ls -A "$T/stdin")" ] || fail "SIGBUS left $(ls -A "$T/stdin")"
echo "input_truncated: ok"
