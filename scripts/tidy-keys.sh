#!/usr/bin/env bash
# Prints one line "KEY UNIT" for every translation unit scripts/lint.sh tidies: KEY is a
# SHA-256 of everything clang-tidy's verdict on UNIT depends on — clang-tidy's version,
# .clang-tidy, lint.sh's own arguments, the unit's compile command (with the checkout's and
# the build folder's paths made relative, so two clones agree), and the path and contents of
# every file the unit includes, system headers too, as the build's compiler recorded them
# (`ninja -t deps`). Equal keys mean clang-tidy would read exactly the same input, so a unit
# whose key is listed in .ci/tidy-clean (written by `lint.sh BUILD --record` after a clean
# run) need not be tidied again. Needs a built Ninja build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
root=$(pwd -P)
build_abs=$(cd "$build" && pwd -P)
tidy_args=${TIDY_ARGS:-}

# The inputs shared by every unit.
common=$( {
  clang-tidy --version
  sha256sum < .clang-tidy
  printf '%s\n' "$tidy_args"
} | sha256sum | cut -d' ' -f1)

# ninja -t deps: "OBJECT: #deps N, ..." then one indented dependency a line, the source first,
# each relative to the build folder unless absolute. Made absolute here: "SOURCE<TAB>DEP".
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ninja -C "$build" -t deps 2>/dev/null |
  awk -v b="$build_abs/" '
    # Absolute, and without "x/.." or "./" (ninja writes a source as "../solver/…" in one
    # build and as an absolute path in another).
    function abs(p) {
      if (substr(p, 1, 1) != "/") p = b p
      while (match(p, /\/[^\/]+\/\.\.\//) && substr(p, RSTART + 1, 3) != "../")
        p = substr(p, 1, RSTART) substr(p, RSTART + RLENGTH)
      gsub(/\/\.\//, "/", p)
      return p
    }
    /^[^ ].*: #deps/ { src = ""; next }
    /^    / { d = abs($1); if (src == "") src = d; print src "\t" d }' > "$work/deps"

# Every dependency hashed once (symlinks followed: the layers' headers are links).
cut -f2 "$work/deps" | LC_ALL=C sort -u | tr '\n' '\0' | xargs -0 -r sha256sum > "$work/hashes"

# Each source as the repo-relative path git lists.
cut -f1 "$work/deps" | LC_ALL=C sort -u > "$work/sources"
realpath -m --relative-to="$root" $(cat "$work/sources") | paste - "$work/sources" > "$work/units"

# The compile command of each source.
awk -F'"' '/"command":/ { cmd = $4 } /"file":/ { print $4 "\t" cmd }' \
  "$build/compile_commands.json" > "$work/commands"

mapfile -t units < <(git ls-files 'solver/*.cpp' 'raytrace/*.cpp' 'preview/*.cpp')
for unit in "${units[@]}"; do
  src=$(awk -F'\t' -v u="$unit" '$1 == u { print $2; exit }' "$work/units")
  if [ -z "$src" ]; then  # not built: nothing vouches for it
    echo "unbuilt $unit"
    continue
  fi
  {
    echo "$common"
    awk -F'\t' -v s="$root/$unit" '$1 == s { print $2 }' "$work/commands"
    awk -F'\t' -v s="$src" '$1 == s { print $2 }' "$work/deps" | LC_ALL=C sort -u |
      awk 'NR == FNR { h[substr($0, 67)] = $1; next } { print $0, h[$0] }' "$work/hashes" -
  } | sed -e "s|$build_abs|@BUILD|g" -e "s|$root|@ROOT|g" | LC_ALL=C sort | sha256sum |
    awk -v u="$unit" '{ print $1, u }'
done
