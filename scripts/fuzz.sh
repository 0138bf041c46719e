#!/usr/bin/env bash
# Fuzzes every reader of hostile input: builds the libFuzzer harnesses of tests/fuzz/ with
# clang (-fsanitize=fuzzer,address,undefined) into build-fuzz/, writes their seed corpora,
# runs each for SECONDS (default 60) and prints, per harness, the inputs tried, the crashes
# and the hangs. A crash's input is kept as build-fuzz/fuzz/<harness>/crash-* (leak-*, oom-*;
# a hang's as timeout-*): copy it into tests/fuzz/regressions/<harness>/ to keep it fixed.
#
#   bash scripts/fuzz.sh [SECONDS] [HARNESS...]      e.g. bash scripts/fuzz.sh 300 lesson scene
#
# libFuzzer stops at its first crash; the run then goes on from the corpus it has grown,
# until the harness's time is up, so one crash does not end the search.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(lesson scene png solve_args render_args preview_args)
hang_seconds=10  # one input running longer than this is a hang (libFuzzer's -timeout)

cxx=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$cxx" ]; then
  echo "fuzz.sh: needs clang++ and libFuzzer (clang-14, libclang-rt-14-dev: scripts/install-deps.sh)" >&2
  exit 2
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DWALK_FUZZ=ON -DWALK_BUILD_BENCH=OFF \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER"} >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("${h}_fuzz"); done
# walk-render writes the scene seed; it is only linking once scene_fuzz's libraries are built.
[[ " ${harnesses[*]} " == *" scene "* ]] && targets+=(walk-render)
cmake --build build-fuzz -j "${WALK_JOBS:-$(nproc)}" --target "${targets[@]}"

export ASAN_OPTIONS="$(grep -v '^#' tests/sanitizer/asan.options | paste -sd:)"
export UBSAN_OPTIONS="$(grep -v '^#' tests/sanitizer/ubsan.options | paste -sd:)"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
work=$root/build-fuzz/fuzz
mkdir -p "$work"

# The seeds: the lessons, dumped scenes, PNGs of every kind, typical command lines (one
# argument a line).
write_seeds() {
  local harness=$1 seeds=$work/$1/seeds
  rm -rf "$seeds" && mkdir -p "$seeds"
  case $harness in
    lesson) cp lessons/*.toml "$seeds"/ ;;
    scene)
      local i=0
      for walk in "--figure stick --at step:0.5" "--figure monster --at lift:0.5" \
        "--figure snowman --at pullup:0.3 --aperture 0.02 --sky gradient"; do
        # shellcheck disable=SC2086  # $walk is several arguments
        ASAN_OPTIONS=detect_leaks=0 build-fuzz/walk-render still $walk --size 32x18 --spp 1 -q \
          -o "$work/scene/seed.png" --dump-scene "$seeds/still$((i++)).json"
      done
      ;;
    png) cp tests/fuzz/seeds/png/*.png "$seeds"/ ;;
    *_args)
      local i=0
      while IFS= read -r line; do
        [ -n "$line" ] && tr ' ' '\n' <<<"$line" >"$seeds/line$((i++))"
      done <"tests/fuzz/seeds/$harness.txt"
      ;;
  esac
}

# Every option name the programs have, for libFuzzer's dictionary of the argument harnesses.
grep -ohE '"--[a-z][a-z0-9-]*' solver/cli/*.cpp raytrace/app/options.cpp preview/options.cpp |
  sort -u | sed 's/$/"/' >"$work/options.dict"

for harness in "${harnesses[@]}"; do
  dir=$work/$harness
  mkdir -p "$dir/corpus" "$dir/tmp" && rm -f "$dir"/run*.log
  write_seeds "$harness"
  dict=()
  [[ $harness == *_args ]] && dict=(-dict="$work/options.dict")
  before=$(ls "$dir" | grep -cE '^(crash|leak|oom|timeout)-' || true)
  inputs=0 runs=0 end=$((SECONDS + seconds))
  while [ $((left = end - SECONDS)) -gt 0 ] && [ "$runs" -lt 100 ]; do
    log=$dir/run$((runs++)).log
    found=$(ls "$dir" | grep -cE '^(crash|leak|oom|timeout)-' || true)
    TMPDIR=$dir/tmp "build-fuzz/${harness}_fuzz" -max_total_time="$left" -timeout="$hang_seconds" \
      -rss_limit_mb=2048 -close_fd_mask=1 -print_final_stats=1 -artifact_prefix="$dir/" "${dict[@]}" \
      "$dir/corpus" "$dir/seeds" >"$log" 2>&1 || true
    ran=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    inputs=$((inputs + ${ran:-0}))
    # Stopped early with nothing new (a seed that crashes again, or libFuzzer's own error):
    # another run would only do the same.
    if [ "$(ls "$dir" | grep -cE '^(crash|leak|oom|timeout)-' || true)" -eq "$found" ] &&
      [ $((end - SECONDS)) -gt 1 ]; then
      echo "fuzz.sh: $harness stopped early without a new finding; see $log" >&2
      break
    fi
  done
  crashes=$(ls "$dir" | grep -cE '^(crash|leak|oom)-' || true)
  hangs=$(ls "$dir" | grep -cE '^timeout-' || true)
  line=$(printf '%-13s %4d s %10d inputs %3d crashes %3d hangs  (%d runs; new since last time: %d)' \
    "$harness" "$seconds" "$inputs" "$crashes" "$hangs" "$runs" $((crashes + hangs - before)))
  echo "$line"
  # Each harness keeps its own line, so runs of different harnesses side by side do not
  # overwrite each other's; summary.txt is remade from all of them.
  echo "$line" >"$dir/summary.txt"
done
echo
echo "fuzz.sh: ${seconds} s a harness; artifacts and logs in build-fuzz/fuzz/<harness>/"
echo "fuzz.sh: the last run of every harness (this run's: ${harnesses[*]}):"
cat "$work"/*/summary.txt | tee "$work/summary.txt.tmp.$$"
mv "$work/summary.txt.tmp.$$" "$work/summary.txt"
