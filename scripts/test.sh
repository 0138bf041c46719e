#!/usr/bin/env bash
# The whole test suite: install, build (warnings are errors), lint (clang-format and
# clang-tidy), and run every test through ctest, a test that misses a tool failing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
WALK_WERROR=ON bash scripts/build.sh
bash scripts/lint.sh build
cd build
# install-deps.sh installed every tool the tests drive (ffmpeg, xvfb-run, oiiotool, ...):
# here a missing one fails its test instead of skipping it (tests/support/tool_check.h).
export WALK_REQUIRE_TOOLS=1
ctest --output-on-failure -j "$(nproc)" --timeout 600
