#!/usr/bin/env bash
# Configures and builds Walkcycle (Release) into build/. WALK_WERROR=ON (as scripts/test.sh
# sets it) makes every compiler warning an error; unset, the build keeps what it had, so the
# main job after the tests does not rebuild everything.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release ${WALK_WERROR:+-DWALK_WERROR="$WALK_WERROR"} >/dev/null
cmake --build build -j "$(nproc)"
