#!/usr/bin/env bash
# Imports walk-solve's BVH of every figure into Blender (Debian's blender package) with the
# importer's defaults and checks each joint, frame by frame, against the timeline's CSV
# (tools/bvh_blender_check.py). Not part of the test suite: Blender is a large install.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v blender >/dev/null; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends blender
fi
[ -x build/walk-solve ] || { bash scripts/install-deps.sh && bash scripts/build.sh; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for figure in monster monster2 snowman stick; do
  for mode in exact seed natural; do
    # "natural" is the natural gait (exact IK, feet with a bone to the toe); not the monster's.
    walk=(--figure "$figure" --steps 3 --ik "$mode")
    if [ "$mode" = natural ]; then
      [ "$figure" = monster ] && continue
      walk=(--figure "$figure" --steps 4 --gait natural)
    fi
    ./build/walk-solve "${walk[@]}" --format bvh -o "$dir/$figure.bvh"
    ./build/walk-solve "${walk[@]}" -o "$dir/$figure.csv"
    echo "== $figure, $mode"
    blender -b --factory-startup --python tools/bvh_blender_check.py -- \
      "$dir/$figure.bvh" "$dir/$figure.csv" 2>&1 | sed -n '/^bvh_blender_check/,/^all joints\|^FAILED/p'
    # The checker exits 1 on a mismatch, but Blender's own exit status hides it: grep.
    blender -b --factory-startup --python tools/bvh_blender_check.py -- \
      "$dir/$figure.bvh" "$dir/$figure.csv" 2>&1 | grep -q "^all joints within" ||
      { echo "check-bvh-blender: $figure ($mode) does not match in Blender" >&2; exit 1; }
  done
done
echo "check-bvh-blender: every figure's BVH matches its timeline in Blender"
