#!/usr/bin/env bash
# Many parts against one: the same 200,000-triangle grid (500 x 200 quads) written as 1 to
# 100,000 parts, either objects (`o`, one material) or material changes (`usemtl`, cycling
# through 8 materials of an MTL), loaded by the editor's reader (obj_load_bench: load_ms) and
# drawn as the window's viewport draws it (`--bench --viewport`, 2 lights, 1320x820: median ms).
# Prints a Markdown table. With BEFORE set to another phong-editor (an older build), its frame
# time of the objects is a column of its own, measured in the same run.
# A benchmark, not a test.
#   [BEFORE=old/phong-editor] tests/bench/many_parts.sh [build folder] [frames]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build/release}
frames=${2:-20}
work=$(mktemp -d "${TMPDIR:-/tmp}/phong-many-parts-XXXXXX")
trap 'rm -rf "$work"' EXIT
python3 - "$work" <<'PY'
import sys
work = sys.argv[1]
W, H = 500, 200
verts = "".join(f"v {i / W * 2 - 1:.5f} {j / H * 0.8 - 0.4:.5f} {0.05 * ((i * 7 + j * 3) % 11) / 11:.5f}\n"
                for j in range(H + 1) for i in range(W + 1))
quads = [(j * (W + 1) + i + 1, j * (W + 1) + i + 2, (j + 1) * (W + 1) + i + 2, (j + 1) * (W + 1) + i + 1)
         for j in range(H) for i in range(W)]
with open(f"{work}/grid.mtl", "w") as f:
    for m in range(8):
        f.write(f"newmtl m{m}\nKd {0.2 + 0.1 * m:.2f} 0.5 {0.9 - 0.1 * m:.2f}\nKs 0.5 0.5 0.5\nNs 40\n")
for n in (1, 10, 100, 1000, 10000, 100000):
    per = len(quads) // n
    for kind, head in (("objects", "o p{k}\n"), ("materials", "usemtl m{m}\n")):
        with open(f"{work}/{kind}-{n}.obj", "w") as f:
            f.write("mtllib grid.mtl\n" + verts)
            for k in range(n):
                f.write(head.format(k=k, m=k % 8))
                f.write("".join(f"f {a} {b} {c} {d}\n" for a, b, c, d in quads[k * per:(k + 1) * per]))
PY
frame_ms() { # editor model
  "$1" --headless --bench --viewport --model "$2" --lights 2 --size 1320x820 --frames "$frames" |
    sed -E 's/.*"median_ms":([0-9.e+-]+).*/\1/' | awk '{ printf "%.1f", $1 }'
}
header="| parts | objects: load ms | objects: frame ms | material changes: load ms | material changes: frame ms |"
rule="|---:|---:|---:|---:|---:|"
if [ -n "${BEFORE:-}" ]; then header+=" objects: frame ms before |"; rule+="---:|"; fi
echo "$header"
echo "$rule"
for n in 1 10 100 1000 10000 100000; do
  row="| $n"
  for kind in objects materials; do
    load=$("$build/tests/obj_load_bench" "$work/$kind-$n.obj" | sed -E 's/.*"load_ms": ([0-9.]+).*/\1/')
    row+=" | $load | $(frame_ms "$build/bin/phong-editor" "$work/$kind-$n.obj")"
  done
  [ -z "${BEFORE:-}" ] || row+=" | $(frame_ms "$BEFORE" "$work/objects-$n.obj")"
  echo "$row |"
done
