#!/usr/bin/env bash
# The main job: install, build, and solve + render the default walk into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/walk-solve --figure stick --steps 4 -o out/walk.csv
./build/walk-solve --figure stick --steps 4 --format json -o out/walk.json
# The same person walking as people do (docs/natural.md): a first step, four steady ones
# and a closing step.
./build/walk-solve --figure stick --gait natural --steps 6 -o out/walk_natural.csv
echo "wrote out/walk.csv, out/walk.json and out/walk_natural.csv"

# The renders (docs/render.md): the stick person, the most complete figure. Adaptive
# sampling (--noise, on by default) stops converged pixels early.
render=./build/walk-render
$render still --figure stick --at step:0.5 --size 1280x720 --spp 64 -q -o out/still.png
$render strip --figure stick --steps 4 --poses 7 --size 1280x600 --spp 32 -q -o out/strip.png
$render still --figure stick --gait natural --steps 6 --at single:0.5:2 --size 1280x720 --spp 64 \
  -q -o out/still_natural.png
$render strip --figure stick --gait natural --steps 6 --poses 9 --size 1280x600 --spp 32 -q \
  -o out/strip_natural.png
$render turntable --figure stick --at step:0.5 --size 640x360 --spp 20 --turntable-frames 48 \
  -q -o out/turntable --video out/turntable.mp4
echo "wrote out/still.png, out/strip.png, out/strip_contact.png, their natural-gait twins"
echo "(out/still_natural.png, out/strip_natural.png, out/strip_natural_contact.png),"
echo "out/turntable/ and out/turntable.mp4"
