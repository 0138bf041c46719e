#!/usr/bin/env bash
# Renders a walk's sequence across a Slurm job array, and assembles its video in a job
# that depends on it. Task i of n renders every n-th frame from the i-th (walk-render
# --shard i/n --resume) into one shared folder. Frames are independent and bit-identical
# whichever task renders them; --resume skips the frames already complete, so a task
# submitted again renders only what it is missing. The count n is given (--shards N or
# WALK_SHARDS), never read from the array: a task re-submitted alone (--array=3) is an
# array of one. CPUs: what the job was given (--cpus-per-task, SLURM_CPUS_PER_TASK); the
# script asks for none itself, so it never waits for a node bigger than the cluster has.
#
#   n=4; args="--figure stick --steps 8"
#   jid=$(sbatch --parsable --array=0-$((n - 1)) --cpus-per-task=2 \
#           scripts/slurm-sequence.sh --shards $n $args)
#   sbatch --dependency=afterok:$jid scripts/slurm-sequence.sh --assemble $args
#
# The assemble job (walk-render assemble) checks that every frame is there, whole and
# made by this walk and settings, and writes the video at the walk's own frame rate; if
# one is not, it names it and fails, writing nothing. If task 3 died, its afterok never
# holds; submit the task again, and the assemble after it:
#
#   rid=$(sbatch --parsable --array=3 scripts/slurm-sequence.sh --shards $n $args)
#   sbatch --dependency=afterok:$rid scripts/slurm-sequence.sh --assemble $args
#
# WALK_RENDER (default ./build/walk-render), WALK_OUT (out/sequence) and WALK_VIDEO
# (WALK_OUT.mp4) choose the program, the folder and the video. The walk's options after
# --shards/--assemble go to walk-render as they are: give both jobs the same.
# tests/farm/slurm_test.sh runs this recipe on a one-node cluster.
#
#SBATCH --job-name=walk-render
#SBATCH --time=02:00:00
#SBATCH --output=walk-render-%A_%a.log
set -euo pipefail

render=${WALK_RENDER:-./build/walk-render}
out=${WALK_OUT:-out/sequence}
shards=${WALK_SHARDS:-}
assemble=0
while [ $# -gt 0 ]; do
  case $1 in
    --shards) shards=${2:?--shards needs a count}; shift 2 ;;
    --shards=*) shards=${1#--shards=}; shift ;;
    --assemble) assemble=1; shift ;;
    *) break ;;
  esac
done

if [ "$assemble" = 1 ]; then
  exec "$render" assemble "$out" --video "${WALK_VIDEO:-${out%/}.mp4}" -q "$@"
fi
case $shards in
  '' | *[!0-9]* | 0)
    echo "slurm-sequence.sh: the shard count is '${shards}'; give --shards N or WALK_SHARDS=N" \
      "(N >= 1, the array's full size: a re-submitted task is an array of one)" >&2
    exit 2
    ;;
esac
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-$((shards - 1))}"
# walk-render checks the index against the count (--shard auto/N reads SLURM_ARRAY_TASK_ID).
exec "$render" sequence --shard "auto/$shards" --resume --threads "${SLURM_CPUS_PER_TASK:-0}" \
  -q -o "$out" "$@"
