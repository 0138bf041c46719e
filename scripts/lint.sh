#!/usr/bin/env bash
# The code's own checks, run by scripts/test.sh after the build: clang-format (the layout of
# every source file is .clang-format's) and clang-tidy (.clang-tidy's bug and performance
# checks, as errors) on every source file of the three programs (the tests are formatted
# but not tidied: parsing Catch2 for 30 more files would add minutes to every CI run). Needs build/ configured
# (its compile_commands.json). Prints each finding as file:line: message; exits non-zero
# on any. The build's GCC flags are clang-tidy's too; GCC-only warning options (-Wno-restrict)
# are unknown to clang, and with WALK_WERROR=ON that would be an error, so it is silenced.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
status=0

mapfile -t sources < <(git ls-files '*.h' '*.cpp')
if ! clang-format --dry-run --Werror "${sources[@]}" 2>/tmp/walk-format.$$; then
  grep -E '^[^ ].*(warning|error):' /tmp/walk-format.$$ | sed 's/ \[-Wclang-format-violations\]//' | sort -u
  echo "lint: clang-format: the files above differ from .clang-format (run clang-format -i on them)"
  status=1
fi
rm -f /tmp/walk-format.$$

mapfile -t units < <(git ls-files 'solver/*.cpp' 'raytrace/*.cpp' 'preview/*.cpp')
jobs=$(nproc)
if ! printf '%s\n' "${units[@]}" |
  xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option 2>/dev/null |
  grep -E '(warning|error):' | sort -u > /tmp/walk-tidy.$$; then
  :  # grep found nothing: clean
fi
if [ -s /tmp/walk-tidy.$$ ]; then
  cat /tmp/walk-tidy.$$
  echo "lint: clang-tidy: $(wc -l < /tmp/walk-tidy.$$) findings"
  status=1
fi
rm -f /tmp/walk-tidy.$$
[ $status -eq 0 ] && echo "lint: clang-format and clang-tidy clean (${#sources[@]} files formatted, ${#units[@]} units tidied)"
exit $status
