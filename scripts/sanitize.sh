#!/usr/bin/env bash
# The test suite built with AddressSanitizer and UBSan (WALK_SANITIZE=ON) into build-sanitize/,
# and run through ctest: any memory error, undefined behaviour or leak stops the program that
# has it, so its test fails. Not part of .ci/run: on 2 cores it takes far longer than the
# normal suite.
#
#   bash scripts/sanitize.sh                 everything (the renderer and the class view too)
#   bash scripts/sanitize.sh --solver-only   solver/ only: the model, io, course, cli, layout
#                                            and fuzz-regression tests (a quarter of the build)
#   bash scripts/sanitize.sh --only course_tests,cli_tests
#                                            only these test binaries, and only their tests
#   bash scripts/sanitize.sh [...] -- ARGS   ARGS go to ctest (e.g. -R lesson)
#
# The sanitizers' settings, and the leaks of libraries we do not own that they must not
# report, are in tests/sanitizer/ (one comment per suppression).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
configure=(-DWALK_SANITIZE=ON)
ctest_args=()
build_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --solver-only)
      configure+=(-DWALK_BUILD_RENDER=OFF -DWALK_BUILD_PREVIEW=OFF -DWALK_BUILD_BENCH=OFF)
      # These run walk-render or walk-preview as programs, which this build does not have.
      ctest_args+=(-E "walk-render|walk-preview")
      ;;
    --only)
      shift
      build_args=(--target ${1//,/ })
      ctest_args+=(-R "^(${1//,/|}):")
      ;;
    --) shift; ctest_args+=("$@"); break ;;
    *) echo "sanitize.sh: unknown argument '$1' (see the comment at its top)" >&2; exit 2 ;;
  esac
  shift
done
# RelWithDebInfo: optimised like the product (so the same code runs), with line numbers in
# every report.
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${configure[@]}" \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER"} >/dev/null
cmake --build build-sanitize -j "${WALK_JOBS:-$(nproc)}" "${build_args[@]}"
export ASAN_OPTIONS="$(grep -v '^#' tests/sanitizer/asan.options | paste -sd:)"
export UBSAN_OPTIONS="$(grep -v '^#' tests/sanitizer/ubsan.options | paste -sd:)"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
cd build-sanitize
# walk-preview's GL tests run with leak checking off (ASan and UBSan stay on): Mesa's
# llvmpipe leaks at exit from its JIT-compiled code, which LSan can only name
# "<unknown module>" (frames 1 deep), so no suppression can match it; see lsan.supp.
ctest --output-on-failure -j "${WALK_JOBS:-$(nproc)}" --timeout 1800 "${ctest_args[@]}" \
  -E '^preview_gl_tests:'
if [ -x preview_gl_tests ] && { [ ${#build_args[@]} -eq 0 ] || [[ " ${build_args[*]} " == *" preview_gl_tests "* ]]; }; then
  ASAN_OPTIONS=${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0} \
    ctest --output-on-failure -j "${WALK_JOBS:-$(nproc)}" --timeout 1800 -R '^preview_gl_tests:'
fi
