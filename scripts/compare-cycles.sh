#!/usr/bin/env bash
# walk-render against Blender Cycles on the main job's still (docs/cycles.md): the same
# scene (walk-render --dump-scene, rebuilt in Cycles by tools/cycles_scene.py), 320x180,
# 2 threads, a ladder of samples per pixel for each, each image compared with ITS OWN
# renderer's converged reference (tools/image_rmse.py), and the time each needs to 1%.
#
#   bash scripts/compare-cycles.sh            # WALK_BIN=./build/walk-render by default
#   cp build/walk-render build/walk_image_codec.so /tmp/ && WALK_BIN=/tmp/walk-render \
#     bash scripts/compare-cycles.sh  # a snapshot, if someone may rebuild meanwhile (the
#                                     # codec .so must sit beside it: walk-render loads it there)
#   WR_LADDER="4 8 16" CY_LADDER="4 8 16" WR_REF=256 CY_REF=128 bash scripts/compare-cycles.sh
#   SCENE_ARGS="--figure snowman --at pullup:0.3 --sky gradient" OUT=out/compare-snowman \
#     SIZE=160x90 bash scripts/compare-cycles.sh              # another scene
#
# walk-render runs twice: its biased default (--clamp 20 --regularize 0.3) and --unbiased,
# each with its own ladder and reference (UNBIASED=0 skips the second); Cycles' reference
# is rendered a second time unbiased too (tools/cycles_scene.py --unbiased: clamp and filter
# glossy off), for the per-region table only (CY_UNBIASED=0 skips it). Everything runs
# under `nice -n $NICE` (15): the machine is shared.
#
# Output: $OUT (out/compare/: scene.json, every image, runs.tsv, table.txt, regions.txt,
# side_by_side.png).
set -euo pipefail
cd "$(dirname "$0")/.."

WALK_BIN=${WALK_BIN:-./build/walk-render}
THREADS=${THREADS:-2}
SIZE=${SIZE:-320x180}
WR_LADDER=${WR_LADDER:-"4 8 16 32 64 128 256"}
CY_LADDER=${CY_LADDER:-"4 8 16 32 64 128 256 512"}
WR_REF=${WR_REF:-512}   # samples in EACH of the two reference halves (seeds 1001, 1002)
CY_REF=${CY_REF:-768}
UNBIASED=${UNBIASED:-1}          # also walk-render --unbiased, its own ladder and reference
WU_LADDER=${WU_LADDER:-$WR_LADDER}
WU_REF=${WU_REF:-$WR_REF}
CY_UNBIASED=${CY_UNBIASED:-$UNBIASED}  # also Cycles' reference with --unbiased (regions only)
SCENE_ARGS=${SCENE_ARGS:-"--figure stick --at step:0.5"}  # the main job's still
NICE=${NICE:-15}
OUT=${OUT:-out/compare}
nice_() { nice -n "$NICE" "$@"; }

if ! command -v blender >/dev/null 2>&1; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y blender
fi
if ! command -v oiiotool >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y openimageio-tools
fi
[ -x "$WALK_BIN" ] || { echo "compare-cycles.sh: no $WALK_BIN (bash scripts/build.sh)" >&2; exit 2; }

mkdir -p "$OUT"
echo "# $(date -u '+%F %T UTC'); $(uptime)" | tee "$OUT/load.txt"
blender --version | head -1 | tee -a "$OUT/load.txt"
echo "walk-render: $WALK_BIN sha256 $(sha256sum "$WALK_BIN" | cut -c1-16), built $(date -u -r "$WALK_BIN" '+%F %T UTC'); git HEAD $(git rev-parse --short HEAD 2>/dev/null || echo '?')" | tee -a "$OUT/load.txt"

# The scene: the main job's still (stick person, mid-stride) unless SCENE_ARGS says otherwise.
# shellcheck disable=SC2086  # SCENE_ARGS is a list of options
"$WALK_BIN" still $SCENE_ARGS --size "$SIZE" --spp 1 --threads "$THREADS" -q \
  --dump-scene "$OUT/scene.json" -o "$OUT/dump_preview.png"

RUNS="$OUT/runs.tsv"
printf '#renderer\tkind\tsamples\tseconds\tseconds_total\texr\n' >"$RUNS"

now() { date +%s.%N; }

# walk-render: fixed samples (--noise 0: adaptive sampling off, as Cycles' below), its
# defaults otherwise (Sobol', --clamp 20, --regularize 0.3, --max-depth 8).
# seconds = the render's own walk:render_seconds; total = the process (parse, BVH, write).
walk() {  # kind spp seed name [renderer label, extra args]
  local kind=$1 spp=$2 seed=$3 name=$4 label=${5:-walk-render}
  shift 4
  [ $# -gt 0 ] && shift
  local t0 t1 exr="$OUT/wr_$name.exr"
  t0=$(now)
  nice_ "$WALK_BIN" still --scene "$OUT/scene.json" --spp "$spp" --seed "$seed" --noise 0 \
    --threads "$THREADS" -q --format both -o "$exr" "$@"
  t1=$(now)
  local s
  s=$(oiiotool --info -v "$exr" | sed -n 's/.*walk:render_seconds: "\(.*\)"/\1/p')
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$label" "$kind" "$spp" "$s" "$(echo "$t1 - $t0" | bc -l)" "$exr" >>"$RUNS"
  echo "$label $kind spp=$spp seed=$seed $*: ${s}s"
}

# Cycles: seconds = sampling only (Blender's own clock from 'Sample 0/N' to 'Finished');
# total = the whole bpy.ops.render.render() (scene sync, BVH, world map, sampling), never
# Blender's start-up or file writing.
cycles() {  # kind spp seed name [extra args]
  local kind=$1 spp=$2 seed=$3 name=$4
  shift 4
  local exr="$OUT/cy_$name.exr" log="$OUT/cy_$name.log"
  if ! nice_ blender -b --factory-startup --python tools/cycles_scene.py -- "$OUT/scene.json" \
      "$OUT/cy_$name.png" --exr "$exr" --samples "$spp" --seed "$seed" --threads "$THREADS" "$@" \
      >"$log" 2>&1; then
    if grep -q CYCLES_NO_OIDN "$log"; then
      echo "cycles $name: $(grep CYCLES_NO_OIDN "$log" | cut -d' ' -f2-) -- skipped"
      return 0
    fi
    cat "$log" >&2
    exit 1
  fi
  local total sampling
  total=$(sed -n 's/^CYCLES_RENDER_SECONDS //p' "$log")
  sampling=$(python3 - "$log" <<'EOF'
import re, sys
def secs(t):
    parts = [float(p) for p in t.split(":")]
    v = 0.0
    for p in parts:
        v = v * 60 + p
    return v
start = end = None
for line in open(sys.argv[1], errors="replace"):
    m = re.search(r"\| Time:([0-9:.]+) \|.*\| (Sample 0/\d+|Finished)", line)
    if m:
        if m.group(2).startswith("Sample") and start is None:
            start = secs(m.group(1))
        elif m.group(2) == "Finished":
            end = secs(m.group(1))
print(f"{end - start:.3f}" if start is not None and end is not None else "nan")
EOF
)
  printf 'cycles\t%s\t%s\t%s\t%s\t%s\n' "$kind" "$spp" "$sampling" "$total" "$exr" >>"$RUNS"
  echo "cycles $kind spp=$spp seed=$seed $*: sampling ${sampling}s, render() ${total}s"
}

# Sky probe: the same sky alone (no sun, no ground, no figure), a 120-degree view of the
# zenith, to check the daylight brightness factor (tools/cycles_scene.py's scale/0.06).
python3 - "$OUT/scene.json" "$OUT/sky_probe.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["image"] = {"width": 64, "height": 64}
s["camera"] = {"eye": [0, 0, 0], "target": [0, 1, 0], "up": [1, 0, 0], "vfov_degrees": 120}
s["time_steps"] = [{"spheres": [], "capsules": []}]
s.pop("ground", None)
s["sun"] = None
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
nice_ "$WALK_BIN" still --scene "$OUT/sky_probe.json" --spp 64 --noise 0 --threads "$THREADS" -q \
  -o "$OUT/sky_probe_wr.exr"
nice_ blender -b --factory-startup --python tools/cycles_scene.py -- "$OUT/sky_probe.json" \
  "$OUT/sky_probe_cy.png" --exr "$OUT/sky_probe_cy.exr" --samples 64 --threads "$THREADS" \
  >"$OUT/sky_probe_cy.log" 2>&1
avg() { oiiotool --stats "$1" | sed -n 's/.*Stats Avg: \([^ ]*\) \([^ ]*\) \([^ ]*\).*/\1 \2 \3/p' | head -1; }
python3 - "$(avg "$OUT/sky_probe_wr.exr")" "$(avg "$OUT/sky_probe_cy.exr")" <<'PY' | tee "$OUT/sky_probe.txt"
import sys
w = [float(v) for v in sys.argv[1].split()]
c = [float(v) for v in sys.argv[2].split()]
print("sky probe mean RGB: walk-render", w, "cycles", c,
      "cycles/walk-render", [round(b / a, 4) for a, b in zip(w, c)])
PY

for n in $WR_LADDER; do walk rung "$n" 1 "$n"; done
walk ref "$WR_REF" 1001 ref_a
walk ref "$WR_REF" 1002 ref_b
if [ "$UNBIASED" = 1 ]; then
  for n in $WU_LADDER; do walk rung "$n" 1 "u$n" walk-render-unbiased --unbiased; done
  walk ref "$WU_REF" 1001 uref_a walk-render-unbiased --unbiased
  walk ref "$WU_REF" 1002 uref_b walk-render-unbiased --unbiased
fi

for n in $CY_LADDER; do cycles rung "$n" 1 "$n"; done
cycles ref "$CY_REF" 1001 ref_a
cycles ref "$CY_REF" 1002 ref_b
# OpenImageDenoise (labelled, not in the ladder's headline); Debian's 3.4.1 lacks it.
cycles rung 16 1 16_oidn --denoise
if [ "$CY_UNBIASED" = 1 ]; then  # not a renderer of the table: its own file
  RUNS="$OUT/runs_cycles_unbiased.tsv" cycles ref "$CY_REF" 1001 uref_a --unbiased
  RUNS="$OUT/runs_cycles_unbiased.tsv" cycles ref "$CY_REF" 1002 uref_b --unbiased
fi

echo "# after: $(uptime)" | tee -a "$OUT/load.txt"
python3 tools/image_rmse.py "$RUNS" --side-by-side "$OUT/side_by_side.png" | tee "$OUT/table.txt"

# Per region (tools/cycles_regions.py): each converged reference (the mean of its two halves)
# against Cycles', the regions from walk-render's first-hit layers.
mean_of_halves() {  # a.exr b.exr out.exr
  oiiotool "$1" --ch R,G,B "$2" --ch R,G,B --add --mulc 0.5 -o "$3"
}
mean_of_halves "$OUT/wr_ref_a.exr" "$OUT/wr_ref_b.exr" "$OUT/wr_ref.exr"
mean_of_halves "$OUT/cy_ref_a.exr" "$OUT/cy_ref_b.exr" "$OUT/cy_ref.exr"
refs=("$OUT/wr_ref.exr")
if [ "$UNBIASED" = 1 ]; then
  mean_of_halves "$OUT/wr_uref_a.exr" "$OUT/wr_uref_b.exr" "$OUT/wr_uref.exr"
  refs+=("$OUT/wr_uref.exr")
fi
if [ "$CY_UNBIASED" = 1 ]; then
  mean_of_halves "$OUT/cy_uref_a.exr" "$OUT/cy_uref_b.exr" "$OUT/cy_uref.exr"
  refs+=("$OUT/cy_uref.exr")
fi
python3 tools/cycles_regions.py --regions "$OUT/wr_ref_a.exr" "$OUT/cy_ref.exr" "${refs[@]}" |
  tee "$OUT/regions.txt"
