#!/usr/bin/env bash
# The OBJ reader's scaling on the inputs that were once quadratic (issue 19): N faces repeated
# around three positions, a fan of N triangles around one vertex, N objects of one triangle, from
# 1 to 100,000. Prints one line per size and kind: N, load_ms (tests/bench/obj_load_bench.cpp).
#   tests/bench/obj_scale.sh build/release/tests/obj_load_bench
set -euo pipefail
bench=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/phong-obj-scale-XXXXXX")
trap 'rm -rf "$work"' EXIT
printf '%-10s %8s %10s\n' kind N load_ms
for n in 1 10 100 1000 10000 100000; do
  python3 - "$work" "$n" <<'PY'
import math, sys
work, n = sys.argv[1], int(sys.argv[2])
with open(f"{work}/repeated.obj", "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\n" + "f 1 2 3\n" * n)
with open(f"{work}/fan.obj", "w") as f:
    f.write("v 0 0 1\n" + "".join(f"v {math.cos(2*math.pi*i/n):.6f} {math.sin(2*math.pi*i/n):.6f} 0\n" for i in range(n + 1)))
    f.write("".join(f"f 1 {i+2} {i+3}\n" for i in range(n)))
with open(f"{work}/objects.obj", "w") as f:
    f.write("".join(f"o p{i}\nv {i} 0 0\nv {i} 1 0\nv {i}.5 0 1\nf -3 -2 -1\n" for i in range(n)))
PY
  for kind in repeated fan objects; do
    ms=$("$bench" "$work/$kind.obj" | sed -E 's/.*"load_ms": ([0-9.]+).*/\1/')
    printf '%-10s %8d %10s\n' "$kind" "$n" "$ms"
  done
done
