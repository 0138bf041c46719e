#!/usr/bin/env bash
# The larger run of the random-walk invariants (tests/solver/model/random_walk_test.cpp):
# SETS parameter sets a figure (default 20000), each × 2 falls × 2 IK modes, with N drawn up
# to MAX_N (default the range's 10000; ctest draws 1000 sets up to N = 200). Prints, per
# figure, how many walks solved and were refused, the worst seam ratio, the largest seed
# drift and the refusals by kind; exits non-zero if any walk broke an invariant.
#   scripts/random-walks.sh [BUILD_DIR] [SETS] [MAX_N]
set -euo pipefail
build=${1:-build}
export WALK_RANDOM_SETS=${2:-20000}
export WALK_RANDOM_MAX_N=${3:-10000}
start=$(date +%s)
status=0
"$build/model_tests" "[random]" || status=$?
echo "random-walks: ${WALK_RANDOM_SETS} sets a figure, N up to ${WALK_RANDOM_MAX_N}: $(( $(date +%s) - start )) s"
exit "$status"
