#!/usr/bin/env bash
# OBJ load time and peak memory: the editor's reader (obj_load_bench) against assimp
# (`assimp info`, Debian's assimp-utils) on the same files in the same run, alternating, three
# runs each; prints the medians and the ratios. A benchmark, not a test.
#   tests/bench/obj_load_compare.sh BUILD_DIR [FILE.obj ...]
# Without files it makes its own in a temporary folder: a 2-million-triangle grid and a
# 100,000-gon; the Stanford bunny from ../shared/models is added when present.
set -euo pipefail
build=$1; shift
bench=$build/tests/obj_load_bench
command -v assimp >/dev/null || { echo "needs assimp (apt-get install assimp-utils)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/phong-objbench-XXXXXX")
trap 'rm -rf "$work"' EXIT
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  here=$(cd "$(dirname "$0")" && pwd)
  [ -f "$here/../../../shared/models/stanford-bunny.obj" ] && files+=("$here/../../../shared/models/stanford-bunny.obj")
  python3 - "$work" <<'PY'
import math, sys
work = sys.argv[1]
n = 1000  # 1000 x 1000 quads: 2,000,000 triangles
with open(f"{work}/grid-2m.obj", "w") as f:
    for j in range(n + 1):
        for i in range(n + 1):
            x, z = i / n - 0.5, j / n - 0.5
            f.write(f"v {x:.6f} {0.05 * math.sin(20 * x) * math.cos(20 * z):.6f} {z:.6f}\n")
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i + 1
            f.write(f"f {a} {a + 1} {a + n + 2} {a + n + 1}\n")
k = 100000
with open(f"{work}/polygon-100k.obj", "w") as f:
    for i in range(k):
        t = 2 * math.pi * i / k
        r = 0.9 if i % 2 else 1.0
        f.write(f"v {r * math.cos(t):.7f} {r * math.sin(t):.7f} 0\n")
    f.write("f " + " ".join(str(i + 1) for i in range(k)) + "\n")
PY
  files+=("$work/grid-2m.obj" "$work/polygon-100k.obj")
fi

measure() { # COMMAND... -> "seconds kilobytes", or "failed" when the command refused the file
  if /usr/bin/time -f "%e %M" -o "$work/time" "$@" >/dev/null 2>&1; then tail -1 "$work/time"; else echo failed; fi
}
median() { sort -n | sed -n 2p; }

printf "| file | ours s | assimp s | time ratio (ours/assimp) | ours MB | assimp MB | memory ratio |\n|---|---:|---:|---:|---:|---:|---:|\n"
for file in "${files[@]}"; do
  : >"$work/ours"; : >"$work/theirs"
  for run in 1 2 3; do
    measure "$bench" "$file" >>"$work/ours"
    measure assimp info "$file" >>"$work/theirs"
  done
  if grep -q failed "$work/theirs"; then
    ours_s=$(cut -d' ' -f1 "$work/ours" | median); ours_kb=$(cut -d' ' -f2 "$work/ours" | median)
    printf "| %s | %.2f | refused | | %.0f | refused | |\n" "$(basename "$file")" "$ours_s" "$((ours_kb / 1024))"
    continue
  fi
  ours_s=$(cut -d' ' -f1 "$work/ours" | median); ours_kb=$(cut -d' ' -f2 "$work/ours" | median)
  their_s=$(cut -d' ' -f1 "$work/theirs" | median); their_kb=$(cut -d' ' -f2 "$work/theirs" | median)
  awk -v f="$(basename "$file")" -v os="$ours_s" -v ts="$their_s" -v ok="$ours_kb" -v tk="$their_kb" 'BEGIN {
    printf "| %s | %.2f | %.2f | %.2f | %.0f | %.0f | %.2f |\n", f, os, ts, (ts > 0 ? os / ts : 0), ok / 1024, tk / 1024, (tk > 0 ? ok / tk : 0) }'
done
