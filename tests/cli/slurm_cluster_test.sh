#!/usr/bin/env bash
# tools/farm/slurm-render.sh on a real Slurm cluster: Debian's munged, slurmctld and slurmd started here as a
# one-node cluster (a config written into this test's folder: state, spool, logs and a munge key of its own,
# loopback ports nobody listens on), the script submitted as a 4-task array job with sbatch, the union of the
# parts compared byte for byte with one whole run, and the parts' frame manifests with the whole run's. The
# daemons this test started are stopped by their pids whatever happens.
# usage: slurm_cluster_test.sh KEYFRAMER_RENDER SOURCE_DIR
set -euo pipefail
render=$1 src=$2
for tool in munged slurmctld slurmd sbatch sinfo squeue; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool is missing (tools/setup.sh installs munge, slurmctld, slurmd, slurm-client)"; exit 1; }
done
work=$PWD/slurm-cluster
rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,log,parts,whole,manifests}
chmod 700 "$work/munge"
pids=()
stop_daemons() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_daemons EXIT
trap "exit 1" TERM INT  # so a timeout or ^C still runs the EXIT trap
fail() {
  echo "FAIL: $*"
  for f in "$work"/log/*; do echo "--- $f"; tail -n 20 "$f"; done
  exit 1
}
free_port() {  # a loopback TCP port nobody listens on
  local p
  for p in $(shuf -i 20000-60000 -n 50); do
    ss -Htln "sport = :$p" | grep -q . || { echo "$p"; return; }
  done
  return 1
}

dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/log/munged.log" >"$work/log/munged.out" 2>&1 &
pids+=($!)

host=$(hostname)
ctld_port=$(free_port) && d_port=$(free_port) || fail "no free port"
[ "$ctld_port" != "$d_port" ] || d_port=$((ctld_port + 1))
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=keyframer-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=render Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
# munged makes its socket at once; the Slurm daemons need it.
for _ in $(seq 100); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged made no socket"
slurmctld -D -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
# Up when the node reports idle (usually in a second or two; the bound only keeps a broken set-up from hanging).
state=
for _ in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the node did not come up (state '$state')"
echo "cluster up: slurmctld on 127.0.0.1:$ctld_port, slurmd on :$d_port, node $host idle"

anim=$src/tests/data/square_path.json
opts=(--size 96x64 --steps-per-segment 7)
"$render" "$anim" --out "$work/whole" "${opts[@]}" --manifest "$work/whole.json" >/dev/null 2>&1 || fail "the whole run failed"
# What a user types on a cluster, with the frames and the task logs in this test's folder.
# One CPU a task (the script asks for two) so both of this machine's cores take a task at once.
job=$(KEYFRAMER_HOME=$src KEYFRAMER_RENDER=$render KEYFRAMER_MANIFEST_DIR=$work/manifests \
  sbatch --parsable --array=0-3 --cpus-per-task=1 --chdir="$work" --output="$work/log/task-%A_%a.log" \
  --export=ALL "$src/tools/farm/slurm-render.sh" "$anim" "$work/parts" "${opts[@]}" 2>"$work/log/sbatch.err") ||
  fail "sbatch refused the job: $(cat "$work/log/sbatch.err")"
# Done when squeue lists none of its tasks (polled often: sbatch --wait polls every few seconds).
for _ in $(seq 1200); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.25
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || fail "job $job still queued or running"
for i in 0 1 2 3; do
  grep -q "keyframer-render: wrote steps" "$work/log/task-${job}_$i.log" 2>/dev/null ||
    fail "task $i of job $job wrote no frames"
done
tasks=$(ls "$work"/log/task-*_*.log | wc -l)
[ "$tasks" -eq 4 ] || fail "expected 4 task logs, found $tasks"
frames=$(ls "$work/whole" | wc -l)
diff -r "$work/whole" "$work/parts" || fail "the parts differ from the whole run"
lines() { grep -h '^{"frame"' "$@" | sed 's/,$//' | sort; }
diff <(lines "$work/whole.json") <(lines "$work"/manifests/*.json) >/dev/null || fail "the parts' manifests differ"
echo "job $job (sbatch --array=0-3) ran 4 tasks: their $frames frames equal one whole run byte for byte, manifests too"
