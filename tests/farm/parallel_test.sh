#!/usr/bin/env bash
# GNU parallel over four shards on one machine, the farm recipe of docs/render.md without
# a scheduler: the shards run two at a time into one folder; one is killed in its middle
# and run again, which must render only its missing frames; then `assemble` makes the
# video. The frames must equal one process's render pixel for pixel and the video hold
# every frame of the timeline (issue 28). Without GNU parallel (Debian: parallel) it says
# so and exits 77 (Skipped); under WALK_REQUIRE_TOOLS=1 it fails.
# Usage: parallel_test.sh WALK_RENDER WALK_SOLVE SOURCE_DIR
set -euo pipefail
WALK_RENDER=$1 WALK_SOLVE=$2 SOURCE=$3
source "$SOURCE/tests/farm/farm_lib.sh"
start=$(now)
require_tools "parallel" parallel
require_tools "openimageio-tools" idiff
require_tools "ffmpeg" ffmpeg ffprobe
# moreutils has a parallel of its own, which takes other options.
parallel --version 2>/dev/null | grep -q "GNU parallel" ||
  require_tools "parallel (GNU's, not moreutils')" parallel.gnu-is-missing

WORK=$(mktemp -d /tmp/walk-parallel-test-XXXXXX)
farm=""
stop() {
  # A failed check may leave parallel and its shards running: each by its PID, then the folder.
  if [ -n "$farm" ] && kill -0 "$farm" 2>/dev/null; then
    kill -TERM "$farm" 2>/dev/null || true
    for pid in "$WORK"/shard-*.pid; do [ -f "$pid" ] && kill -KILL "$(cat "$pid")" 2>/dev/null; done
    wait "$farm" 2>/dev/null || true
  fi
  rm -rf "$WORK"
}
trap stop EXIT
out=$WORK/sequence
# One shard's command for parallel: its shell leaves its PID (walk-render's, after exec).
shard() {
  echo "echo \$\$ >$WORK/shard-{}.pid; exec $WALK_RENDER sequence ${WALK_ARGS[*]} --shard {}/4" \
    "--resume --threads 1 -q -o $out"
}

ref_start=$(now)
"$WALK_RENDER" sequence "${WALK_ARGS[@]}" -q -o "$WORK/reference" || fail "the reference render"
one_process=$(seconds_since "$ref_start")

# Shard 3 killed once it has written two of its frames (3, 7, 11, ...).
farm_start=$(now)
parallel --will-cite -j 2 "$(shard)" ::: 0 1 2 3 &
farm=$!
for _ in $(seq 1200); do
  [ "$(frames_of_shard "$out" 3 4)" -ge 2 ] && break
  sleep 0.05
done
kill -KILL "$(cat "$WORK/shard-3.pid")" || fail "shard 3 was not running"
wait "$farm" && fail "parallel said every shard succeeded with shard 3 killed"
farm_seconds=$(seconds_since "$farm_start")
"$WALK_RENDER" assemble "$out" "${WALK_ARGS[@]}" -q 2>"$WORK/refused.txt" &&
  fail "assemble made a video of a folder with shard 3's frames missing"
grep -q "frame_.*: missing" "$WORK/refused.txt" || fail "assemble named no missing frame"
[ ! -e "$out.mp4" ] || fail "assemble refused but left $out.mp4"

before=$(frame_times "$out")
parallel --will-cite -j 2 "$(shard)" ::: 3 || fail "shard 3, run again"
after=$(frame_times "$out")
[ "$(comm -23 <(echo "$before" | sort) <(echo "$after" | sort))" = "" ] ||
  fail "the retry rendered frames again that were complete"
"$WALK_RENDER" assemble "$out" "${WALK_ARGS[@]}" -q || fail "assemble"
same_frames "$out" "$WORK/reference"
video_has_every_frame "$out.mp4"
echo "$(timeline_frames) frames: one process $one_process s; parallel -j 2 over 4 shards, shard 3" \
  "killed: $farm_seconds s; the whole test $(seconds_since "$start") s"
