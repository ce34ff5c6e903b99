#!/usr/bin/env bash
# What shadows cost, on the bunny at 512x512 (--bench, headless), one run, alternating: 1, 4 and
# 8 lights without shadows, and with every light asking for shadows (the first 4 get them) while
# the lights move (each map drawn every frame, as during a drag) and still (the maps reused).
# With OLD_EDITOR (a build from before shadows) it also times OLD and NEW without shadows side by
# side: lights that cast none must cost what they did (within 5 %). Medians of ROUNDS runs.
#   tests/bench/shadow_cost.sh NEW_EDITOR [OLD_EDITOR] [ROUNDS] [FRAMES]
set -euo pipefail
new=$1 old=${2:-} rounds=${3:-5} frames=${4:-40}
bunny=$(cd "$(dirname "$0")/../../.." && pwd)/shared/models/stanford-bunny.obj
[ -f "$bunny" ] || { echo "needs $bunny" >&2; exit 77; }
median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
field() { sed "s/.*\"$1\":\([0-9.]*\).*/\1/"; }
bench() { "$1" --headless --bench --quiet --frames "$frames" --size 512x512 --model "$bunny" "${@:2}"; }
printf '| lights | old, no shadows ms | no shadows ms | shadows, moving ms | shadows, still ms | moving / none | still / none | new / old |\n'
printf '|---:|---:|---:|---:|---:|---:|---:|---:|\n'
for lights in 1 4 8; do
  o=() n=() m=() s=()
  for ((r = 0; r < rounds; ++r)); do
    [ -n "$old" ] && o+=("$(bench "$old" --lights $lights | field median_ms)")
    n+=("$(bench "$new" --lights $lights | field median_ms)")
    line=$(bench "$new" --lights $lights --shadows)
    m+=("$(echo "$line" | field median_ms)") s+=("$(echo "$line" | field median_still_ms)")
  done
  nm=$(printf '%s\n' "${n[@]}" | median) mm=$(printf '%s\n' "${m[@]}" | median) sm=$(printf '%s\n' "${s[@]}" | median)
  if [ -n "$old" ]; then
    om=$(printf '%s\n' "${o[@]}" | median) ratio=$(printf '%.3f' "$(echo "$nm / $om" | bc -l)")
  else
    om=0 ratio=-
  fi
  printf '| %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %s |\n' $lights "$om" "$nm" "$mm" "$sm" \
    "$(echo "$mm / $nm" | bc -l)" "$(echo "$sm / $nm" | bc -l)" "$ratio"
done
