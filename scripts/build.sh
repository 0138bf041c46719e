#!/usr/bin/env bash
# Configures and builds Walkcycle (Release) into build/. WALK_WERROR=ON (as scripts/test.sh
# sets it) makes every compiler warning an error.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DWALK_WERROR="${WALK_WERROR:-OFF}" >/dev/null
cmake --build build -j "$(nproc)"
