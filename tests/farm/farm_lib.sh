# What the farm tests (slurm_test.sh, parallel_test.sh) share: the skip-or-fail rule for a
# missing tool, a tiny sequence, and the checks of a farm's result against one process's.
# Sourced, with WALK_RENDER, WALK_SOLVE and WORK set by the test.

# A test that cannot run here exits 77, which ctest shows as Skipped (SKIP_RETURN_CODE),
# saying why; but under WALK_REQUIRE_TOOLS=1 (scripts/test.sh) a missing tool is a broken
# set-up and fails, as tests/support/tool_check.h has it for the C++ tests.
skip() {
  echo "skipped: $*" >&2
  exit 77
}
fail() {
  echo "FAILED: $*" >&2
  exit 1
}
require_tools() {  # PACKAGE TOOL...
  local package=$1 missing="" tool
  shift
  for tool in "$@"; do
    command -v "$tool" >/dev/null 2>&1 || missing="$missing $tool"
  done
  [ -z "$missing" ] && return 0
  if [ -n "${WALK_REQUIRE_TOOLS:-}" ] && [ "${WALK_REQUIRE_TOOLS}" != 0 ]; then
    fail "missing tool:$missing ($package) is not on PATH, and WALK_REQUIRE_TOOLS says every" \
      "tool the tests use is installed"
  fi
  skip "missing tool:$missing ($package) is not on PATH"
}

# The sequence every farm test renders: small and quick, but each shard's task long enough
# (about a second) to be killed in the middle. The frames are PNG (the video's).
WALK_ARGS=(--figure stick --steps 2 --size 128x72 --spp 4 --noise 0)

now() { date +%s.%N; }
seconds_since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

# The timeline's frame count, from walk-solve's CSV (another program than walk-render).
timeline_frames() {
  if [ ! -s "$WORK/timeline.csv" ]; then
    "$WALK_SOLVE" --figure stick --steps 2 -o "$WORK/timeline.csv" || fail "walk-solve failed"
  fi
  echo $(($(grep -c . "$WORK/timeline.csv") - 1))
}

# Every frame in $1 equals the same frame of the reference folder $2, pixel for pixel, and
# $1 has as many as the timeline, and no temporary. Pixels: the PNGs' image data (IDAT)
# byte for byte, all frames (the encoder is deterministic; the text chunks differ by the
# command line and the time), and OpenImageIO's idiff, another reader than ours, on the
# first and last frames (each idiff loads OpenImageIO's ~260 libraries: 0.3 s a call).
same_frames() {
  local farm=$1 reference=$2 frames f
  frames=$(timeline_frames)
  [ "$(ls "$farm" | grep -c '^frame_[0-9]*\.png$')" -eq "$frames" ] ||
    fail "$farm has $(ls "$farm" | grep -c '^frame_') frames, the timeline $frames"
  python3 - "$farm" "$reference" <<'PY' || fail "$farm's frames differ from one process's"
import pathlib, struct, sys
def idat(path):
    data, at, out = path.read_bytes(), 8, b""
    while at < len(data):
        n, kind = struct.unpack(">I4s", data[at:at + 8])
        if kind == b"IDAT": out += data[at + 8:at + 8 + n]
        at += 12 + n
    return out
farm, reference = map(pathlib.Path, sys.argv[1:])
bad = [p.name for p in sorted(reference.glob("frame_*.png")) if idat(p) != idat(farm / p.name)]
if bad: sys.exit("differ: " + " ".join(bad))
PY
  for f in $(ls "$reference" | grep '^frame_' | sed -n '1,4p;$p'); do
    idiff -q -a "$reference/$f" "$farm/$f" >/dev/null || fail "$farm/$f differs (idiff)"
  done
  [ -z "$(ls -A "$farm" | grep '\.tmp-')" ] || fail "temporaries left in $farm"
}

# The video's decoded frame count (ffprobe) is the timeline's, at the walk's 1/dt = 50/1.
video_has_every_frame() {
  local got
  got=$(ffprobe -v error -count_frames -select_streams v:0 \
    -show_entries stream=r_frame_rate,nb_read_frames -of csv=p=0 "$1") || fail "ffprobe $1"
  [ "$got" = "50/1,$(timeline_frames)" ] || fail "$1: ffprobe says $got, the timeline $(timeline_frames) frames at 50/1"
}

# How many frames of shard I of N (frame % N == I) folder $1 holds (none before it exists).
frames_of_shard() {
  { ls "$1" 2>/dev/null || true; } | sed -n 's/^frame_0*\([0-9][0-9]*\)\.png$/\1/p' |
    awk -v i="$2" -v n="$3" '$1 % n == i' | wc -l
}

# Modification times of every frame in $1, one "name mtime" a line.
frame_times() { (cd "$1" && stat -c '%n %Y.%y' frame_*.png); }
