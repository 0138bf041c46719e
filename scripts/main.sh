#!/usr/bin/env bash
# The main job: install, build, and solve + render the default walk into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/walk-solve --figure monster --steps 2 -o out/walk.csv
./build/walk-solve --figure monster --steps 2 --format json -o out/walk.json
echo "wrote out/walk.csv and out/walk.json"
