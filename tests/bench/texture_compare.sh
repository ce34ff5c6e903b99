#!/usr/bin/env bash
# What texture maps cost: two builds side by side in one run, alternating, on the bunny (no maps:
# the new build may be at most 5 % slower) and the textured cow (the old build draws it without
# its map, so the ratio is what the map costs), headless (--bench, 512x512) and as the window's
# viewport (--bench --viewport, 1320x820), 1 and 8 lights. Prints the median frame time of the
# medians of ROUNDS runs each, and new / old.
#   tests/bench/texture_compare.sh OLD_EDITOR NEW_EDITOR [ROUNDS] [FRAMES]
set -euo pipefail
old=$1 new=$2 rounds=${3:-5} frames=${4:-60}
shared=$(cd "$(dirname "$0")/../../.." && pwd)/shared/models
bunny=$shared/stanford-bunny.obj cow=$shared/textured/pytorch3d-cow/cow.obj
[ -f "$bunny" ] && [ -f "$cow" ] || { echo "needs $bunny and $cow" >&2; exit 77; }
median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
ms() { "$1" --headless --bench --quiet --frames "$frames" "${@:2}" | sed 's/.*"median_ms":\([0-9.]*\).*/\1/'; }
printf '| model | path | lights | old ms | new ms | new / old |\n|---|---|---:|---:|---:|---:|\n'
for model in bunny cow; do
  file=${!model}
  for path in headless viewport; do
    if [ $path = viewport ]; then args=(--viewport --size 1320x820); else args=(--size 512x512); fi
    for lights in 1 8; do
      o=() n=()
      for ((r = 0; r < rounds; ++r)); do
        o+=("$(ms "$old" --model "$file" --lights $lights "${args[@]}")")
        n+=("$(ms "$new" --model "$file" --lights $lights "${args[@]}")")
      done
      om=$(printf '%s\n' "${o[@]}" | median) nm=$(printf '%s\n' "${n[@]}" | median)
      printf '| %s | %s | %d | %.2f | %.2f | %.2f |\n' $model $path $lights "$om" "$nm" "$(echo "$nm / $om" | bc -l)"
    done
  done
done
