#!/usr/bin/env bash
# A Slurm job array of 4 tasks on a one-node Slurm started here on localhost: each task runs
# its own --chunk, and the folder must equal one whole run. Skipped (77) where Slurm can't start.
source "$(dirname "$0")/lib.sh"
need xxhsum
for c in slurmctld slurmd sbatch munged; do
  command -v $c >/dev/null || [ -x /usr/sbin/$c ] || skip "$c is not installed (Debian: slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "starting slurmd needs root"
export PATH="/usr/sbin:$PATH"
S="$T/slurm"; mkdir -p "$S/spool/ctld" "$S/spool/d" "$S/log"
host=$(hostname -s)
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/{print $2}' /proc/meminfo) / 1024 / 2 ))
cat > "$S/slurm.conf" <<CONF
ClusterName=fcdtest
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$S/spool/ctld
SlurmdSpoolDir=$S/spool/d
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=fcd Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$S/slurm.conf"
# munge: reuse a running daemon, else start one with a key of this test's own.
if ! munge -n >/dev/null 2>&1; then
  mkdir -p "$S/munge" && chmod 700 "$S/munge"
  dd if=/dev/urandom of="$S/munge/key" bs=1024 count=1 status=none && chmod 400 "$S/munge/key"
  munged --force --key-file="$S/munge/key" --socket="$S/munge/sock" --pid-file="$S/munge/pid" \
    --log-file="$S/munge/log" --seed-file="$S/munge/seed" 2>/dev/null || skip "munged does not start"
  export MUNGE_SOCKET="$S/munge/sock"
  echo "AuthInfo=socket=$S/munge/sock" >> "$S/slurm.conf"
fi
cleanup() {
  [ -f "$S/slurmd.pid" ] && kill "$(cat "$S/slurmd.pid")" 2>/dev/null || true
  [ -f "$S/slurmctld.pid" ] && kill "$(cat "$S/slurmctld.pid")" 2>/dev/null || true
  [ -f "$S/munge/pid" ] && kill "$(cat "$S/munge/pid")" 2>/dev/null || true
  sleep 0.5; rm -rf "$T"
}
trap cleanup EXIT
slurmctld -f "$S/slurm.conf" 2>/dev/null || skip "slurmctld does not start"
slurmd -f "$S/slurm.conf" 2>/dev/null || skip "slurmd does not start"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed)' && break
  sleep 0.5
done
sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed)' || skip "the Slurm node did not come up: $(tail -3 "$S/log/slurmd.log" 2>/dev/null)"

RANGE=1-48
mkdir "$T/whole" "$T/array"
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/whole" --frames $RANGE
cat > "$S/job.sh" <<JOB
#!/bin/bash
#SBATCH --array=1-4
#SBATCH --output=$S/log/task-%a.out
exec "$FCD" -q deform "$ANIM" "$MESH" -o "$T/array" --frames $RANGE --chunk \${SLURM_ARRAY_TASK_ID}/\${SLURM_ARRAY_TASK_COUNT} --threads 1
JOB
timeout 120 sbatch --wait "$S/job.sh" >/dev/null || fail "the job array failed: $(cat "$S"/log/task-*.out 2>/dev/null)"
diff -r "$T/whole" "$T/array" || fail "4 Slurm array tasks differ from one whole run"
[ -z "$(ls -A "$T/array" | grep -E '\.journal$|\.tmp-')" ] || fail "journal or temporaries left by the array"
echo "Slurm job array of 4 chunks: identical to one whole run"

# One task of a longer array SIGKILLed at a random moment, then run again (as a one-task array)
# with --resume: the folder equals one whole run. Each task writes its pid (exec keeps it).
# 1000 frames a task and the kill within its first 400: the poll below shares two cores with
# four tasks and may not run for a while, so the victim needs frames to spare.
RANGE=1-4000 PER=1000
rm -rf "$T/whole" "$T/array" && mkdir "$T/whole" "$T/array"
"$FCD" -q deform "$ANIM" "$MESH" -o "$T/whole" --frames $RANGE --threads 1
for extra in "" --resume; do
  cat > "$S/job${extra}.sh" <<JOB
#!/bin/bash
#SBATCH --output=$S/log/kill-%a${extra}.out
echo \$\$ > "$S/task-\${SLURM_ARRAY_TASK_ID}${extra}.pid"
exec "$FCD" -q deform "$ANIM" "$MESH" -o "$T/array" --frames $RANGE --chunk \${SLURM_ARRAY_TASK_ID}/4 --threads 1 $extra
JOB
done
victim=$((RANDOM % 4 + 1))
lo=$(( (victim - 1) * PER + 1 )) hi=$(( victim * PER ))
in_victim() { ls "$T/array" | awk -F. -v lo=$lo -v hi=$hi '/^spot\.[0-9]+\.obj$/ && $2 + 0 >= lo && $2 + 0 <= hi' | wc -l; }
timeout 120 sbatch --array=1-4 --wait "$S/job.sh" >/dev/null 2>&1 &
sb=$!
wait_for '[ -s "$S/task-$victim.pid" ] && [ "$(in_victim)" -ge 1 ]' 60 || fail "task $victim of the array never started writing"
# A random moment: once it has written a random number of its frames, stopped at once
# (SIGSTOP, so that it cannot finish between the check and the kill), then SIGKILLed.
target=$((RANDOM % 400 + 1))
wait_for '[ "$(in_victim)" -ge $target ] || ! kill -0 "$(cat "$S/task-$victim.pid")" 2>/dev/null' 60 || true
kill -STOP "$(cat "$S/task-$victim.pid")" 2>/dev/null || true
delay="$(in_victim) frames"
kill -9 "$(cat "$S/task-$victim.pid")" 2>/dev/null || true
wait $sb || true  # the array fails: one of its tasks was killed
[ "$(in_victim)" -lt $PER ] || fail "task $victim had finished before it was killed (after $delay); make the range longer"
# Only whole frames after the kill; the resumed task keeps them (same inodes).
whole_frames "$T/array" "$T/whole" >"$T/whole.list"
[ "$(count_frames "$T/array")" -eq "$(wc -l <"$T/whole.list")" ] || fail "a frame that is not whole after task $victim was killed"
inodes_of "$T/array" "$T/whole.list" >"$T/inodes.before"
timeout 120 sbatch --array=$victim --wait "$S/job--resume.sh" >/dev/null ||
  fail "task $victim run again with --resume failed: $(cat "$S/log/kill-$victim--resume.out" 2>/dev/null)"
[ -z "$(ls -A "$T/array" | grep -E '\.journal$|\.tmp-')" ] || fail "journal or temporaries left after the resumed task"
inodes_of "$T/array" "$T/whole.list" >"$T/inodes.after"
cmp -s "$T/inodes.before" "$T/inodes.after" || fail "task $victim run again with --resume rewrote frames that were whole"
diff -r "$T/whole" "$T/array" >/dev/null ||
  fail "task $victim killed after $delay and resumed: the folder differs from one whole run: $(diff -rq "$T/whole" "$T/array" | head -3)"
echo "Slurm array task $victim SIGKILLed at a random moment ($delay in), resumed: identical to one whole run"
