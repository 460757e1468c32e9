#!/usr/bin/env bash
# Runs a sweep on a real scheduler: starts a one-node Slurm cluster on this machine (Debian's
# slurmctld, slurmd and munge; installed if missing, as root), submits the sweep as a job array —
# each task runs `voxplan sweep --shard $SLURM_ARRAY_TASK_ID/N` — and checks that the shards' CSVs,
# concatenated, equal the same sweep run on one machine, row for row (in sorted order; planning
# seconds aside).
#   bash scripts/slurm_sweep.sh [build-dir] [shards]
# Exit 0 and "equal" when they match; 1 otherwise. The cluster lives in a temporary directory and is
# stopped at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
shards=${2:-4}
voxplan="$build/apps/voxplan"
scenarios="$PWD/examples/block_6x6x6.json $PWD/examples/four_pillars_3x3x6.json"
sweep_args="--teams 1..8 --jobs 1"

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    slurmctld slurmd slurm-client munge >/dev/null
fi

work=$(mktemp -d /tmp/voxplan-slurm.XXXXXX)
chmod 755 "$work"
host=$(hostname -s)
cleanup() {
  for pid in "$work"/*.pid; do [ -f "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true; done
  sleep 1
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a key of our own and a daemon on our own socket.
mkdir -p "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munge/log" --seed-file="$work/munge/seed"

memory=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
cat >"$work/slurm.conf" <<CONF
ClusterName=voxplan
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$work/state" "$work/spool" "$work/out"
export SLURM_CONF="$work/slurm.conf"
slurmctld
slurmd
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 1
done
sinfo

# The sweep as a job array: one shard per task.
cat >"$work/shard.sh" <<JOB
#!/usr/bin/env bash
"$voxplan" sweep $scenarios $sweep_args --shard \$SLURM_ARRAY_TASK_ID/$shards \
  --csv "$work/out/shard_\$SLURM_ARRAY_TASK_ID.csv"
JOB
echo "sbatch --wait --array=0-$((shards - 1)) --cpus-per-task=1 --output=$work/out/%a.log shard.sh"
sbatch --wait --array=0-$((shards - 1)) --cpus-per-task=1 --output="$work/out/%a.log" "$work/shard.sh"

# The shards, concatenated (one header), against the one-machine sweep.
"$voxplan" sweep $scenarios $sweep_args --csv "$work/whole.csv" >/dev/null
{
  head -1 "$work/out/shard_0.csv"
  for i in $(seq 0 $((shards - 1))); do tail -n +2 "$work/out/shard_$i.csv"; done
} >"$work/sharded.csv"
# Shard i holds every N-th build from the i-th, so the rows come in another order: compare them
# sorted; planning_seconds (column 7) is a measurement, not a result.
rows() { tail -n +2 "$1" | cut -d, -f1-6,8- | sort; }
if diff <(rows "$work/whole.csv") <(rows "$work/sharded.csv"); then
  echo "slurm: $shards shards, $(($(wc -l <"$work/whole.csv") - 1)) rows: equal to the one-machine sweep"
else
  echo "slurm: the sharded sweep differs from the one-machine sweep (diff above)"
  exit 1
fi
