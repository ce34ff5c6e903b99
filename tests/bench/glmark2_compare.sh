#!/usr/bin/env bash
# Rendering speed, side by side in one run: phong-editor --bench against glmark2's phong shading
# on glmark2's own bunny with 1, 8 and 32 lights, 512x512 unless a size is given. Prints a
# Markdown table of ms per frame (each the median of three alternating runs) and the ratio ours /
# glmark2 (below 1: we are faster). Flags after the size go to phong-editor: `--viewport` draws as
# the window's viewport does (its interactive frame), `--msaa 4` multisampled. With BEFORE set to
# another phong-editor (an older build), it runs in the same alternation and gets columns of its
# own: a change measured before and after in one run. A benchmark, not a test.
#   [BEFORE=old/phong-editor] tests/bench/glmark2_compare.sh [path/to/phong-editor] [frames] [WxH] [phong-editor flags...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
frames=${2:-200}
size=${3:-512x512}
shift $(( $# < 3 ? $# : 3 ))
extra=("$@")
model=/usr/share/glmark2/models/bunny.obj
command -v glmark2 >/dev/null && [ -f "$model" ] || {
  echo "needs glmark2 and its bunny: apt-get install glmark2-x11 glmark2-data" >&2; exit 2; }

display=:$((100 + $$ % 100))
Xvfb "$display" -screen 0 2100x2100x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null || true' EXIT
sleep 1

median3() { sort -g | sed -n 2p; }
before=${BEFORE:-}
ours_ms() { # lights [editor]
  "${2:-$editor}" --headless --bench --model "$model" --lights "$1" --size "$size" --frames "$frames" "${extra[@]}" |
    sed -E 's/.*"median_ms":([0-9.e+-]+).*/\1/'
}
glmark2_ms() { # lights
  DISPLAY=$display glmark2 --off-screen -s "$size" --frame-end finish \
    -b "shading:shading=phong:model=bunny:num-lights=$1:duration=4" 2>&1 |
    sed -nE 's/.*FrameTime: ([0-9.]+) ms.*/\1/p' | head -1
}

# Three runs of each, alternating, and the median of the three: the machine is shared and noisy.
if [ -n "$before" ]; then
  echo "| lights ($size ${extra[*]}) | glmark2 ms/frame | phong-editor ms/frame | ours / glmark2 | before ms/frame | before / glmark2 |"
  echo "|---:|---:|---:|---:|---:|---:|"
else
  echo "| lights ($size ${extra[*]}) | glmark2 ms/frame | phong-editor ms/frame | ours / glmark2 |"
  echo "|---:|---:|---:|---:|"
fi
for n in 1 8 32; do
  ours=() theirs=() old=()
  for run in 1 2 3; do
    theirs+=("$(glmark2_ms "$n")")
    ours+=("$(ours_ms "$n")")
    [ -z "$before" ] || old+=("$(ours_ms "$n" "$before")")
  done
  t=$(printf '%s\n' "${theirs[@]}" | median3)
  o=$(printf '%s\n' "${ours[@]}" | median3)
  ratio=$(awk -v a="$t" -v b="$o" 'BEGIN { printf "%.2f", b / a }')
  if [ -n "$before" ]; then
    b=$(printf '%s\n' "${old[@]}" | median3)
    printf "| %d | %.2f | %.2f | %s | %.2f | %s |\n" "$n" "$t" "$o" "$ratio" "$b" "$(awk -v a="$t" -v b="$b" 'BEGIN { printf "%.2f", b / a }')"
  else
    printf "| %d | %.2f | %.2f | %s |\n" "$n" "$t" "$o" "$ratio"
  fi
done
