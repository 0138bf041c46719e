#!/usr/bin/env bash
# The whole test suite: install, build (warnings are errors), lint (clang-format and
# clang-tidy), and run every test through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
WALK_WERROR=ON bash scripts/build.sh
bash scripts/lint.sh build
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 600
