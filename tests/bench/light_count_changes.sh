#!/usr/bin/env bash
# What a change of the light count costs a replay, as a new user on a new machine meets it (Mesa's
# on-disk shader cache off): two sessions of 16 snapshots each, on the sphere at 512x512, one
# adding a light before each snapshot (1 to 17 lights), one changing kd before each. Prints the
# wall time of each replay (median of three, alternating) and their ratio. A benchmark, not a test.
#   tests/bench/light_count_changes.sh [path/to/phong-editor]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$work" <<'PY'
import json, math, sys
work = sys.argv[1]
def session(events):
    return {"format": "phong-session", "version": 2,
            "scene": {"model": {"primitive": "sphere"},
                      "lights": [{"id": "l0", "position": [2, 2, 3], "ld": [0.1, 0.1, 0.1], "ls": [0.1, 0.1, 0.1]}]},
            "events": events}
lights, edits = [], []
for i in range(16):
    a = 0.4 * i
    lights.append({"op": "add_light", "light": {"id": "l%d" % (i + 1), "position": [2 * math.cos(a), 2 * math.sin(a), 2],
                                                "ld": [0.05, 0.05, 0.05], "ls": [0.05, 0.05, 0.05], "enabled": True}})
    lights.append({"op": "snapshot", "name": "s%02d" % i})
    edits.append({"op": "set", "path": "materials.default.kd", "value": 0.2 + 0.04 * i})
    edits.append({"op": "snapshot", "name": "s%02d" % i})
json.dump(session(lights), open(work + "/lights.json", "w"))
json.dump(session(edits), open(work + "/edits.json", "w"))
PY

seconds() { # session
  local start end
  start=$(date +%s.%N)
  MESA_SHADER_CACHE_DISABLE=true "$editor" --headless --quiet --replay "$work/$1.json" --out "$work/out-$1" --size 512x512
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
median3() { sort -g | sed -n 2p; }
l=(); e=()
for _ in 1 2 3; do l+=("$(seconds lights)"); e+=("$(seconds edits)"); done
lm=$(printf '%s\n' "${l[@]}" | median3); em=$(printf '%s\n' "${e[@]}" | median3)
printf '| 16 light-count changes | 16 plain edits | ratio |\n|---:|---:|---:|\n| %.2f s | %.2f s | %.2f |\n' \
  "$lm" "$em" "$(echo "$lm / $em" | bc -l)"
