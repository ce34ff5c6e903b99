#!/usr/bin/env bash
# Headless start-up, side by side in one run: a bare surfaceless EGL context that clears and reads
# back a 64x64 framebuffer (egl_startup_bench), the same context that also compiles the smallest
# program and draws one triangle with it (egl_startup_bench --draw: the floor for anything that
# shades), against `phong-editor --headless --render` of the sphere at 64x64 to a PNG, start to
# exit. Medians of 11 alternating runs, Mesa's shader cache on (as a second start meets it) and off
# (a first start on a new machine). Ratios are to the bare context. A benchmark, not a test.
#   tests/bench/startup_compare.sh [build folder]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build/release}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
seconds() { local s e; s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
echo "| shader cache | bare EGL | bare EGL, one triangle drawn | ratio | phong-editor --render | ratio |"
echo "|---|---:|---:|---:|---:|---:|"
for cache in on off; do
  bare=() drawn=() ours=()
  for _ in $(seq 11); do
    if [ "$cache" = off ]; then export MESA_SHADER_CACHE_DISABLE=true; else unset MESA_SHADER_CACHE_DISABLE; fi
    bare+=("$(seconds "$build/tests/egl_startup_bench")")
    drawn+=("$(seconds "$build/tests/egl_startup_bench" --draw)")
    ours+=("$(seconds "$build/bin/phong-editor" --headless --quiet --render --primitive sphere --size 64x64 --out "$out/s.png")")
  done
  b=$(printf '%s\n' "${bare[@]}" | median); d=$(printf '%s\n' "${drawn[@]}" | median)
  o=$(printf '%s\n' "${ours[@]}" | median)
  printf '| %s | %.3f s | %.3f s | %.2f | %.3f s | %.2f |\n' "$cache" "$b" "$d" "$(echo "$d / $b" | bc -l)" "$o" \
    "$(echo "$o / $b" | bc -l)"
done
