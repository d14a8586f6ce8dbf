#!/bin/bash
# SPDX-License-Identifier: MIT
# CTest cluster.slurm: the Slurm sweep of docs/cluster.md on a one-node cluster this script
# starts and stops. Usage: run_slurm.sh <source dir> <build dir> <scratch dir>
# In <scratch dir> (emptied first): munged with a fresh key and its own socket, slurmctld and
# slurmd on two free loopback ports; then the doc's `slurm sweep` block (4 shards, 5 trials per
# cell), a wait for the queue to empty, and the doc's `sweep check` block (cmp against the
# unsharded run). The daemons are stopped on exit, whatever happens. Exit 77 (skipped) without
# slurm-wlm, munge or root.
set -u
src=$1 build=$2 scratch=$3
doc_blocks=(/usr/bin/python3 "$src/tests/docs/doc_blocks.py")

for tool in munged munge slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIPPED: $tool not found (Debian packages slurm-wlm, munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIPPED: the test's cluster runs its daemons as root"
  exit 77
fi

rm -rf "$scratch" && mkdir -p "$scratch/state" "$scratch/spool" "$scratch/run" || exit 1
chmod 0755 "$scratch"
pids=()
stop_daemons() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null; done
}
trap stop_daemons EXIT
show_logs() {
  for log in "$scratch"/*.log; do echo "--- $log"; tail -n 30 "$log"; done
}
# wait_for <seconds> <command...>: polls every 0.2 s.
wait_for() {
  local limit=$1; shift
  local deadline=$((SECONDS + limit))
  until "$@"; do
    if [ $SECONDS -ge $deadline ]; then return 1; fi
    sleep 0.2
  done
}

# ---- munge: its own key and socket ----
head -c 1024 /dev/urandom > "$scratch/munge.key" && chmod 0400 "$scratch/munge.key" || exit 1
socket="$scratch/munge.socket"
munged --foreground --force --socket="$socket" --key-file="$scratch/munge.key" \
  --log-file="$scratch/munged.log" --pid-file="$scratch/munged.pid" --seed-file="$scratch/munged.seed" \
  >>"$scratch/munged.log" 2>&1 &
pids+=($!)
if ! wait_for 10 test -S "$socket"; then echo "FAILED: munged did not start"; show_logs; exit 1; fi

# ---- slurm: two free loopback ports, one node with this machine's cores ----
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in socks])')
node=$(hostname -s)
cat > "$scratch/slurm.conf" <<CONF
ClusterName=swarmbottest
SlurmctldHost=${node}(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${socket}
StateSaveLocation=${scratch}/state
SlurmdSpoolDir=${scratch}/spool
SlurmctldPidFile=${scratch}/slurmctld.pid
SlurmdPidFile=${scratch}/slurmd.pid
SlurmctldLogFile=${scratch}/slurmctld.log
SlurmdLogFile=${scratch}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
NodeName=${node} NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=sweep Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$scratch/slurm.conf"
slurmctld -D -i >>"$scratch/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D >>"$scratch/slurmd.log" 2>&1 &
pids+=($!)
node_idle() { sinfo -h -o %T 2>/dev/null | grep -qx idle; }
if ! wait_for 30 node_idle; then echo "FAILED: the node did not become idle"; show_logs; exit 1; fi
echo "cluster up after ${SECONDS} s (slurmctld :${ctld_port}, slurmd :${slurmd_port})"

# ---- the doc's sweep ----
run="$scratch/run"
ln -s "$build" "$run/build" || exit 1
"${doc_blocks[@]}" "$run" "slurm sweep" --replace "shards=50 trials=5000" "shards=4 trials=5" \
  "$src/docs/cluster.md" || { show_logs; exit 1; }
# Done when the queue is empty; a failed shard leaves the merge pending for good (afterok).
queue_done() {
  local queue
  queue=$(squeue -h -o "%i %T %r" 2>/dev/null) || return 1
  case "$queue" in *DependencyNeverSatisfied*) return 0 ;; esac
  [ -z "$queue" ]
}
if ! wait_for 120 queue_done; then echo "FAILED: jobs still queued"; squeue; show_logs; exit 1; fi
if [ -n "$(squeue -h 2>/dev/null)" ]; then
  echo "FAILED: a shard failed, the merge can never run"; squeue; cat "$run"/results/*.out; exit 1
fi
echo "sweep done after ${SECONDS} s"
if [ ! -s "$run/results/all.json" ]; then
  echo "FAILED: no results/all.json"; cat "$run"/results/*.out 2>/dev/null; show_logs; exit 1
fi
cat "$run/results/merge.out"
"${doc_blocks[@]}" "$run" "sweep check" --replace "trials=5000" "trials=5" "$src/docs/cluster.md" || exit 1
echo "merged Slurm shards equal the unsharded run (${SECONDS} s)"
