#!/usr/bin/env bash
# Frame time against the number of lights and the image size, for both paths (deferred, the
# default for single-sampled targets, and forward), on glmark2's bunny: one Markdown table of
# median ms per frame. A benchmark, not a test.
#   tests/bench/scale_report.sh [path/to/phong-editor] [frames] [model.obj]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
frames=${2:-40}
model=${3:-/usr/share/glmark2/models/bunny.obj}
[ -f "$model" ] || { echo "no model at $model (apt-get install glmark2-data, or name one)" >&2; exit 2; }
lights=(1 2 4 8 16 32 64)
sizes=(256 512 1024 2048)
ms() { "$editor" --headless --bench --model "$model" --frames "$frames" "$@" | sed -E 's/.*"median_ms":([0-9.e+-]+).*/\1/'; }
header="| path | size |"; rule="|---|---:|"
for n in "${lights[@]}"; do header+=" $n light$([ "$n" = 1 ] || echo s) |"; rule+="---:|"; done
echo "$header"; echo "$rule"
for path in deferred forward; do
  flag=(); [ "$path" = forward ] && flag=(--forward)
  for s in "${sizes[@]}"; do
    row="| $path | ${s}x${s} |"
    for n in "${lights[@]}"; do row+=" $(printf '%.1f' "$(ms --lights "$n" --size "${s}x${s}" "${flag[@]}")") |"; done
    echo "$row"
  done
done
