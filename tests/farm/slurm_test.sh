#!/usr/bin/env bash
# A real Slurm cluster of one node, made in a temporary folder and run by this test alone:
# munged, slurmctld and slurmd as its own processes (in the foreground, with their own
# configuration, keys, state and pid files), stopped by PID when it ends. On it, the farm
# recipe of scripts/slurm-sequence.sh: a 4-task array of a small sequence plus the
# assemble job that depends on it; one task killed in the middle and submitted again,
# which must render only its missing frames; then the frames must equal one process's
# render pixel for pixel and the video hold every frame of the timeline (issue 28).
# It needs root (the daemons' users and the munge key) and Debian's slurm-wlm and munge:
# without them it says so and exits 77 (Skipped); under WALK_REQUIRE_TOOLS=1 a missing
# tool fails it. Usage: slurm_test.sh WALK_RENDER WALK_SOLVE SOURCE_DIR
set -euo pipefail
WALK_RENDER=$1 WALK_SOLVE=$2 SOURCE=$3
source "$SOURCE/tests/farm/farm_lib.sh"
start=$(now)

[ "$(id -u)" = 0 ] || skip "the Slurm test runs munged, slurmctld and slurmd as root; run as root"
export PATH="$PATH:/usr/sbin:/sbin"
require_tools "slurm-wlm, munge" munged slurmctld slurmd sbatch squeue scontrol scancel
require_tools "openimageio-tools" idiff
require_tools "ffmpeg" ffmpeg ffprobe

WORK=$(mktemp -d /tmp/walk-slurm-test-XXXXXX)
pids=()
stop() {
  # The private cluster's jobs (SLURM_CONF is ours), then every daemon by its PID, the
  # youngest first; then the folder.
  local i
  [ ${#pids[@]} -lt 3 ] || scancel --full --user=root 2>/dev/null || true
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    for _ in $(seq 50); do kill -0 "${pids[i]}" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "${pids[i]}" 2>/dev/null || true
  done
  if [ "${KEEP_WORK:-0}" = 1 ]; then echo "kept $WORK" >&2; else rm -rf "$WORK"; fi
}
trap stop EXIT

# Two free TCP ports for slurmctld and slurmd (bound once by Python to find them).
read -r ctld_port d_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$WORK"/{munge,ctld,d,out}
chmod 700 "$WORK/munge"
dd if=/dev/urandom of="$WORK/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$WORK/munge/munge.key"
munged --foreground --force --key-file="$WORK/munge/munge.key" \
  --socket="$WORK/munge/munge.socket" --pid-file="$WORK/munge/munged.pid" \
  --log-file="$WORK/munge/munged.log" --seed-file="$WORK/munge/munged.seed" \
  >"$WORK/munge/munged.out" 2>&1 &
pids+=($!)

export SLURM_CONF=$WORK/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=walktest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$WORK/munge/munge.socket
StateSaveLocation=$WORK/ctld
SlurmdSpoolDir=$WORK/d
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1
MpiDefault=none
ReturnToService=2
MinJobAge=600
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=walk Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
# munged's socket first: the Slurm daemons authenticate through it from their start.
for _ in $(seq 50); do [ -S "$WORK/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$WORK/munge/munge.socket" ] || fail "munged did not start: $(cat "$WORK/munge/munged.log")"
slurmctld -D -i -f "$SLURM_CONF" >"$WORK/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$WORK/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  state=$(scontrol show node "$host" -o 2>/dev/null | grep -o 'State=[A-Z+]*' || true)
  [ "$state" = "State=IDLE" ] && break
  sleep 0.1
done
[ "$state" = "State=IDLE" ] ||
  fail "the node is not idle ($state): $(tail -3 "$WORK/slurmctld.log" "$WORK/slurmd.log")"
echo "cluster up in $(seconds_since "$start") s"

job_state() { scontrol show job "$1" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' '; }
wait_gone() {  # JOBID...: until squeue lists none of them
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  fail "jobs $* still queued: $(squeue)"
}

# The reference: one process rendering every frame with every core, timed.
ref_start=$(now)
"$WALK_RENDER" sequence "${WALK_ARGS[@]}" -q -o "$WORK/reference" || fail "the reference render"
one_process=$(seconds_since "$ref_start")

cd "$WORK"
script=$SOURCE/scripts/slurm-sequence.sh
export WALK_RENDER
# The same frames as a 4-task array, untouched: its wall time against the one process's,
# from the first sbatch to the last task's end.
array_start=$(now)
cid=$(WALK_OUT=$WORK/out/clean sbatch --parsable --array=0-3 --cpus-per-task=1 \
  --output="$WORK/clean-%a.log" "$script" --shards 4 "${WALK_ARGS[@]}")
wait_gone "$cid"
array_seconds=$(seconds_since "$array_start")
same_frames "$WORK/out/clean" "$WORK/reference"

# Again with task 3 killed in its middle, and the assemble job after the array.
export WALK_OUT=$WORK/out/sequence WALK_VIDEO=$WORK/out/walk.mp4
jid=$(sbatch --parsable --array=0-3 --cpus-per-task=1 --output="$WORK/task-%a.log" \
  "$script" --shards 4 "${WALK_ARGS[@]}")
aid=$(sbatch --parsable --dependency=afterok:"$jid" --output="$WORK/assemble.log" \
  "$script" --assemble "${WALK_ARGS[@]}")
# Task 3 killed in the middle: running, with a frame of its own (3, 7, 11, ...) written.
killed=0
for _ in $(seq 1200); do
  if [ "$(frames_of_shard "$WALK_OUT" 3 4)" -ge 2 ] && [ "$(job_state "${jid}_3")" = "JobState=RUNNING " ]; then
    scancel --signal=KILL "${jid}_3"
    killed=1
    break
  fi
  sleep 0.05
done
[ "$killed" = 1 ] || fail "task 3 wrote no frame to be killed after: $(job_state "$jid")"
wait_gone "$jid"
case $(job_state "${jid}_3") in
  *COMPLETED*) fail "task 3 finished before it was killed; nothing was retried" ;;
esac
# The assemble job's afterok can never hold now: it waits, and made no video.
sleep 1
[ ! -e "$WALK_VIDEO" ] || fail "a video was made with task 3 dead"
before=$(frame_times "$WALK_OUT")
rendered=$(echo "$before" | wc -l)
frames=$(timeline_frames)
[ "$rendered" -lt "$frames" ] || fail "task 3 left no frame missing ($rendered of $frames)"

# The retry: task 3 alone (an array of one: SLURM_ARRAY_TASK_COUNT=1), then the assemble.
scancel "$aid"
retry_start=$(now)
rid=$(sbatch --parsable --array=3 --cpus-per-task=1 --output="$WORK/retry-%a.log" \
  "$script" --shards 4 "${WALK_ARGS[@]}")
aid=$(sbatch --parsable --dependency=afterok:"$rid" --output="$WORK/assemble.log" \
  "$script" --assemble "${WALK_ARGS[@]}")
wait_gone "$rid" "$aid"
retry_seconds=$(seconds_since "$retry_start")
[ "$(job_state "$rid")" = "JobState=COMPLETED " ] || fail "the retry: $(job_state "$rid"): $(cat "$WORK"/retry-*.log)"
[ "$(job_state "$aid")" = "JobState=COMPLETED " ] || fail "assemble: $(job_state "$aid"): $(cat "$WORK/assemble.log")"
# Only task 3's missing frames were rendered again: every frame there before is untouched.
after=$(frame_times "$WALK_OUT")
[ "$(comm -23 <(echo "$before" | sort) <(echo "$after" | sort))" = "" ] ||
  fail "the retry rendered frames again that were complete"
same_frames "$WALK_OUT" "$WORK/reference"
video_has_every_frame "$WALK_VIDEO"
echo "$frames frames on $cpus CPUs: one process $one_process s, the 4-task array (1 CPU a task)" \
  "$array_seconds s; killed in task 3 with $rendered frames done, the retry and assemble" \
  "$retry_seconds s; the whole test $(seconds_since "$start") s"
