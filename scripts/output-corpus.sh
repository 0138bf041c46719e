#!/usr/bin/env bash
# The outputs of the three programs over every figure, gait, IK mode, fall and lesson, and
# their refusals, into one folder, so that a refactoring can show it changed no output:
#
#   bash scripts/output-corpus.sh build /tmp/before      # on the tree before the change
#   bash scripts/output-corpus.sh build /tmp/after       # on the tree after it
#   bash scripts/output-corpus.sh --compare /tmp/before /tmp/after
#
# Text (CSV, JSON, BVH, SVG, reports, handouts, messages, exit codes) must be byte-identical;
# images (PNG, EXR) pixel-identical by OpenImageIO's idiff. walk-preview's snapshots need
# Xvfb (xvfb-run); about two minutes on 2 cores.
set -uo pipefail

if [ "${1:-}" = "--compare" ]; then
  before=$2 after=$3 bad=0 n=0
  while IFS= read -r -d '' f; do
    rel=${f#"$before"/}
    n=$((n + 1))
    if [ ! -e "$after/$rel" ]; then echo "missing: $rel"; bad=$((bad + 1)); continue; fi
    if cmp -s "$f" "$after/$rel"; then continue; fi
    case $rel in
      *.png | *.exr)
        if ! idiff -q -a "$f" "$after/$rel" >/dev/null 2>&1; then
          echo "pixels differ: $rel"; bad=$((bad + 1))
        fi ;;
      *) echo "bytes differ: $rel"; bad=$((bad + 1)) ;;
    esac
  done < <(find "$before" -type f -print0 | sort -z)
  while IFS= read -r -d '' f; do
    rel=${f#"$after"/}
    [ -e "$before/$rel" ] || { echo "new: $rel"; bad=$((bad + 1)); }
  done < <(find "$after" -type f -print0)
  echo "$n outputs compared, $bad differ"
  [ "$bad" -eq 0 ]
  exit
fi

build=$(cd "$1" && pwd)
out=$2
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$(dirname "$0")/.."
solve=$build/walk-solve render=$build/walk-render preview=$build/walk-preview

# run NAME CMD...: the command's standard output, error and exit status, as three files.
# Paths inside messages are made relative to the corpus folder, the programs' to BUILD/.
run() {
  local name=$1
  shift
  "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo $? >"$out/$name.rc"
  sed -i "s#$out/##g; s#$build/#BUILD/#g" "$out/$name.stdout" "$out/$name.stderr"
}

for prog in walk-solve walk-render walk-preview; do run "help-$prog" "$build/$prog" --help; done

# The seed's gait: every figure, IK mode and fall, every timeline format and the plots.
for fig in monster monster2 snowman stick; do
  for ik in exact seed; do
    for fall in quadratic pendulum; do
      w="$fig-$ik-$fall"
      walk=(--figure "$fig" --ik "$ik" --fall "$fall" --steps 2)
      for fmt in csv json bvh; do run "solve-$w-$fmt" "$solve" "${walk[@]}" --format "$fmt" -o "$out/$w.$fmt"; done
      run "solve-$w-stdout" "$solve" "${walk[@]}"
      run "report-$w" "$solve" "${walk[@]}" --report
      run "plot-$w" "$solve" "${walk[@]}" --plot "$out/$w-plot.svg"
    done
  done
  run "plotpng-$fig" "$solve" --figure "$fig" --steps 2 --plot "$out/$fig-plot.png"
done
# The natural gait: the two-kneed figures.
for fig in monster2 snowman stick; do
  w="$fig-natural"
  walk=(--figure "$fig" --gait natural --steps 4)
  for fmt in csv json bvh; do run "solve-$w-$fmt" "$solve" "${walk[@]}" --format "$fmt" -o "$out/$w.$fmt"; done
  run "report-$w" "$solve" "${walk[@]}" --report
  run "plot-$w" "$solve" "${walk[@]}" --plot "$out/$w-plot.svg"
  run "plotpng-$w" "$solve" "${walk[@]}" --plot "$out/$w-plot.png"
done
# The lessons: their checks and handouts (a handout's figures come from walk-render).
for lesson in lessons/*.toml; do
  l=$(basename "$lesson" .toml)
  run "lesson-$l" "$solve" --lesson "$lesson"
  run "handout-$l" "$solve" --lesson "$lesson" --handout "$out/handout-$l"
done
# Refusals: one line each, the same in every program that takes the walk options.
refusals=(
  "--set s=0.8" "--figure stik" "--gait natural --ik seed" "--figure monster --gait natural"
  "--set N=0" "--set theta1=95" "--steps 0" "--format xml" "--at nowhere:0.5" "--set c1=-60 --set s=0.8"
  "--lesson /nonexistent.toml" "--set dt=abc" "--gait natural --steps 1000 --set s=9"
)
i=0
for r in "${refusals[@]}"; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  run "refuse-$i-solve" "$solve" $r
  # shellcheck disable=SC2086
  run "refuse-$i-render" "$render" still $r --size 32x18 --spp 1 -q -o "$out/refused-$i.png"
done

# walk-render: every driver, small, both image formats, and the scene it dumps.
for fig in monster monster2 snowman stick; do
  run "still-$fig" "$render" still --figure "$fig" --size 64x36 --spp 2 -q -o "$out/still-$fig.png" \
    --dump-scene "$out/still-$fig-scene.json"
done
for fig in monster2 stick; do
  run "still-$fig-natural" "$render" still --figure "$fig" --gait natural --size 64x36 --spp 2 -q \
    -o "$out/still-$fig-natural.png"
done
run still-exr "$render" still --figure stick --size 48x27 --spp 2 -q -o "$out/still.exr"
run still-both "$render" still --figure snowman --size 48x27 --spp 2 -q --format both -o "$out/both"
run strip "$render" strip --figure stick --steps 1 --poses 3 --size 320x180 --spp 2 -q -o "$out/strip.png"
run strip-natural "$render" strip --figure stick --gait natural --steps 2 --poses 3 --size 320x180 --spp 2 -q \
  -o "$out/strip-natural.png"
run strip-exr "$render" strip --figure monster --steps 1 --poses 2 --size 320x180 --spp 1 -q -o "$out/strip.exr"
run turntable "$render" turntable --figure snowman --turntable-frames 3 --size 48x27 --spp 1 -q -o "$out/turntable"
run sequence "$render" sequence --figure monster2 --frames 0-3 --size 48x27 --spp 1 -q -o "$out/sequence"

# walk-preview: snapshots of every figure and view, the plot, the onion skin, a lesson, status.
if command -v xvfb-run >/dev/null; then
  snap() {
    local name=$1
    shift
    run "preview-$name" xvfb-run -a -s "-screen 0 1280x720x24" "$preview" --size 640x360 "$@" \
      --snapshot "$out/preview-$name.png" --print-status
  }
  for fig in monster monster2 snowman stick; do snap "$fig" --figure "$fig" --at step:0.5; done
  snap natural --figure stick --gait natural --plot
  snap orbit --figure snowman --view orbit --onion states
  snap front --figure stick --view front --at pullup:0.3
  snap plot --figure monster2 --plot --at lift:0.5
  snap lesson3 --lesson lessons/03-step.toml
  snap lesson9 --lesson lessons/09-natural.toml --plot
  snap keys1 --figure stick --keys "e,down,down,a,k,m"
  snap keys2 --figure monster2 --keys "n,n,right,right,f1,f3,f6,f7,l,],space"
  snap keys3 --figure monster --keys "2,g,b,o,c,-,h"
  snap keys4 --figure snowman --keys "4,v,e,comma,.,tab,+,pageup,pagedown,3,f"
  snap seedexact --figure stick --ik seed --keys m
fi
echo "corpus: $(find "$out" -type f | wc -l) files in $out"
