#!/usr/bin/env bash
# Renders a walk's sequence across a Slurm job array: task i of n renders every n-th frame
# from the i-th (walk-render --shard i/n) into one shared folder. Frames are independent
# and bit-identical whichever task renders them, and --resume lets a re-submitted array
# skip frames already complete.
#
#   sbatch --array=0-15 scripts/slurm-sequence.sh --figure stick --steps 8
#   # when every task has finished, assemble the video once:
#   ffmpeg -framerate 50 -i out/sequence/frame_%04d.png -pix_fmt yuv420p out/sequence.mp4
#
#SBATCH --job-name=walk-render
#SBATCH --cpus-per-task=8
#SBATCH --time=02:00:00
#SBATCH --output=walk-render-%A_%a.log
set -euo pipefail

render=${WALK_RENDER:-./build/walk-render}
out=${WALK_OUT:-out/sequence}
index=${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-N}
count=${SLURM_ARRAY_TASK_COUNT:?submit with sbatch --array=0-N}

exec "$render" sequence --shard "$index/$count" --resume --threads "${SLURM_CPUS_PER_TASK:-0}" \
  -q -o "$out" "$@"
