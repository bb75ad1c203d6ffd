#!/usr/bin/env bash
# The README's Slurm recipe (experiments/examples/sweep.sh) under a real single-node Slurm that
# this test starts itself (munged, slurmctld, slurmd, a private configuration on loopback under
# the build tree): an array of 4 shards, one running task cancelled as a pre-emption would and
# resubmitted, then the merge as a dependent job. The merged database must hold exactly the
# runs (keys and lengths) of the same sweep run in one process. Exit 77 (skipped, one line)
# where Slurm cannot start.
#   recipe_test.sh SOURCE_DIR SENSEPATH_BIN WORK_DIR
set -euo pipefail
src=$1 bin=$2 work=$3
skip() { echo "slurm recipe test: skipped: $*"; exit 77; }
for tool in munged slurmctld slurmd sbatch squeue scancel sqlite3; do
  command -v "$tool" > /dev/null || skip "$tool not installed (scripts/install-deps --slurm)"
done
[[ $(id -u) -eq 0 ]] || skip "needs root to run slurmd"

rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,log,run/build/bin}
chmod 700 "$work/munge"
work=$(cd "$work" && pwd)
pids=()
cleanup() {
  for pidfile in "$work"/slurmd.pid "$work"/slurmctld.pid "$work"/munge/munged.pid; do
    [[ -f $pidfile ]] && kill "$(cat "$pidfile")" 2> /dev/null || true
  done
  sleep 0.5
  for pidfile in "$work"/slurmd.pid "$work"/slurmctld.pid "$work"/munge/munged.pid; do
    [[ -f $pidfile ]] && kill -9 "$(cat "$pidfile")" 2> /dev/null || true
  done
}
trap cleanup EXIT

# munge: a fresh key and socket of our own.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed" > /dev/null 2>&1 || skip "munged did not start"

# Two free loopback ports.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cat > "$work/slurm.conf" <<CONF
ClusterName=sensepath
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
touch "$work/cgroup.conf"
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 || skip "slurmctld did not start"
slurmd -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 || skip "slurmd did not start"
for _ in $(seq 100); do
  state=$(sinfo -h -o %T 2> /dev/null || true)
  [[ $state == idle ]] && break
  sleep 0.2
done
[[ ${state:-} == idle ]] || skip "the node did not come up (state '${state:-none}'; see $work/log)"

# The sweep: 4 shards of a small deterministic config, each a few seconds.
cd "$work/run"
ln -sf "$bin" build/bin/sensepath
cat > small.yaml <<YAML
name: small
scenarios: {generate: {targets: 3, count: 8, seed: 5}}
planners:
  - potential-single
  - lrta
  - branch-single
steps_rad: [0.235, 0.294]
time_limit_s: 0
YAML
cp "$src/experiments/examples/sweep.sh" .
export CONFIG=$work/run/small.yaml SHARDS=4
array=$(sbatch --parsable --array=1-4 --cpus-per-task=1 --time=10 --output=slurm-%A_%a.out sweep.sh)
# Pre-empt task 2 once it is running and has committed a run.
for _ in $(seq 300); do
  [[ $(squeue -h -j "${array}_2" -o %T 2> /dev/null) == RUNNING && -s results/small-2.sqlite ]] && break
  sleep 0.1
done
scancel "${array}_2"
for _ in $(seq 100); do
  [[ -z $(squeue -h -j "${array}_2" 2> /dev/null) ]] && break
  sleep 0.1
done
kept=$(sqlite3 results/small-2.sqlite 'SELECT count(*) FROM runs' 2> /dev/null || echo 0)
echo "slurm recipe test: task 2 of job $array cancelled with $kept of its 12 runs committed"
resubmitted=$(sbatch --parsable --array=2 --cpus-per-task=1 --time=10 --output=slurm-%A_%a.out sweep.sh)
merge=$(sbatch --parsable --dependency=afterany:$array,afterok:$resubmitted --output=merge.out \
  --wrap "build/bin/sensepath merge results/small.sqlite results/small-*.sqlite")
for _ in $(seq 1200); do
  [[ -z $(squeue -h 2> /dev/null) ]] && break
  sleep 0.25
done
[[ -z $(squeue -h) ]] || { echo "slurm recipe test: jobs still queued after 5 minutes" >&2; squeue >&2; exit 1; }
cat merge.out
[[ -f results/small.sqlite ]] || { echo "slurm recipe test: no merged database (job $merge)" >&2; cat slurm-*.out >&2; exit 1; }

# The same sweep in one process, --jobs 1 as each task ran, so the memory shares and keys agree.
build/bin/sensepath experiment small.yaml --jobs 1 --db one.sqlite 2> /dev/null
query="SELECT run_key, length FROM runs ORDER BY run_key"
if ! diff <(sqlite3 one.sqlite "$query") <(sqlite3 results/small.sqlite "$query") > diff.txt; then
  echo "slurm recipe test: merged database differs from a one-process run:" >&2
  head diff.txt >&2
  exit 1
fi
echo "slurm recipe test: $(sqlite3 results/small.sqlite 'SELECT count(*) FROM runs') runs merged from 4 shards (task 2 pre-empted and resubmitted) equal a one-process run"
