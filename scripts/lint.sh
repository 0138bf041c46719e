#!/usr/bin/env bash
# The code's own checks, run by scripts/test.sh after the build: clang-format (the layout of
# every source file is .clang-format's) and clang-tidy (.clang-tidy's bug and performance
# checks, as errors) on every source file of the three programs (the tests are formatted
# but not tidied: parsing Catch2 for 30 more files would add minutes to every CI run). Needs build/ configured
# (its compile_commands.json). Prints each finding as file:line: message; exits non-zero
# on any. The build's GCC flags are clang-tidy's too; GCC-only warning options (-Wno-restrict)
# are unknown to clang, and with WALK_WERROR=ON that would be an error, so it is silenced;
# so is GCC's -ffat-lto-objects (raytrace/CMakeLists.txt), an optimisation flag clang lacks.
#
# clang-tidy takes ~12 s a unit (Eigen), so a unit whose inputs are exactly those of a clean
# run is not tidied again: scripts/tidy-keys.sh hashes everything its verdict depends on
# (clang-tidy's version, .clang-tidy, the compile command, every included file's contents),
# and .ci/tidy-clean lists the keys of units tidied clean. `lint.sh BUILD --record` tidies
# what changed and rewrites that list with every clean unit's key (commit it with the change);
# `lint.sh BUILD --all` tidies every unit whatever the list says.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
mode=${2:-}
case "$mode" in "" | --record | --all) ;; *)
  echo "lint: unknown option '$mode' (allowed: --record, --all)" >&2
  exit 2
  ;;
esac
status=0
tidy_args="-p $build --quiet --extra-arg=-Wno-unknown-warning-option --extra-arg=-Wno-ignored-optimization-argument"

mapfile -t sources < <(git ls-files '*.h' '*.cpp')
if ! clang-format --dry-run --Werror "${sources[@]}" 2>/tmp/walk-format.$$; then
  grep -E '^[^ ].*(warning|error):' /tmp/walk-format.$$ | sed 's/ \[-Wclang-format-violations\]//' | sort -u
  echo "lint: clang-format: the files above differ from .clang-format (run clang-format -i on them)"
  status=1
fi
rm -f /tmp/walk-format.$$

keys=$(TIDY_ARGS="$tidy_args" bash scripts/tidy-keys.sh "$build")
units=()
vouched=0
while read -r key unit; do
  if [ "$mode" != --all ] && [ -f .ci/tidy-clean ] && grep -qxF "$key $unit" .ci/tidy-clean; then
    vouched=$((vouched + 1))
  else
    units+=("$unit")
  fi
done <<<"$keys"
jobs=$(nproc)
# Each unit tidied on its own, its findings in a log of its own: a unit is clean when its log
# has none (a header's finding shows in every unit that includes it), so --record keeps the
# clean units' keys even when another unit has findings, and the next run tidies only those.
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
if [ ${#units[@]} -gt 0 ]; then
  # shellcheck disable=SC2016  # $0 and $1 are the inner shell's
  printf '%s\n' "${units[@]}" | LOGS=$logs TIDY_ARGS="$tidy_args" xargs -P "$jobs" -I{} sh -c \
    'clang-tidy $TIDY_ARGS "$1" 2>/dev/null | grep -E "(warning|error):" > "$LOGS/$(printf %s "$1" | md5sum | cut -c1-16).log"; true' _ {}
fi
clean_units=()
for unit in "${units[@]}"; do
  log="$logs/$(printf %s "$unit" | md5sum | cut -c1-16).log"
  if [ -f "$log" ] && [ ! -s "$log" ]; then clean_units+=("$unit"); fi
done
sort -u "$logs"/*.log > "$logs/all" 2>/dev/null || true
if [ -s "$logs/all" ]; then
  cat "$logs/all"
  echo "lint: clang-tidy: $(wc -l < "$logs/all") findings in $((${#units[@]} - ${#clean_units[@]})) units"
  status=1
fi
if [ "$mode" = --record ]; then
  # The vouched units and the ones tidied clean now; a unit with findings is left out.
  {
    while read -r key unit; do
      [ "$key" = unbuilt ] && continue
      if [ -f .ci/tidy-clean ] && grep -qxF "$key $unit" .ci/tidy-clean; then
        echo "$key $unit"
      elif printf '%s\n' "${clean_units[@]}" | grep -qxF "$unit"; then
        echo "$key $unit"
      fi
    done <<<"$keys"
  } | sort -k2 > .ci/tidy-clean.tmp.$$
  mv .ci/tidy-clean.tmp.$$ .ci/tidy-clean
  echo "lint: recorded $(wc -l < .ci/tidy-clean) clean units in .ci/tidy-clean"
fi
if [ $status -eq 0 ]; then
  echo "lint: clang-format and clang-tidy clean (${#sources[@]} files formatted, ${#units[@]} units tidied, $vouched unchanged since a clean run in .ci/tidy-clean)"
fi
exit $status
