#!/usr/bin/env bash
# The README's two commands:
#   ./run.sh editor [FILE]  installs what is missing, builds the editor (release) and starts it
#   ./run.sh test           installs what is missing, builds release and ASan+UBSan, runs ctest on both,
#                           then runs every fuzz target for 20 s (the fuzz preset, clang)
#   ./run.sh fuzz [SECONDS] builds the fuzz targets and runs each for SECONDS (default 300)
set -euo pipefail
cd "$(dirname "$0")"
jobs=$(nproc 2>/dev/null || echo 2)

build() { # preset [target]: every target, or the one named (and what it needs)
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j"$jobs" ${2:+--target "$2"}
}

case "${1:-}" in
  editor)
    shift
    third_party/install-deps.sh
    build release phong-editor # the editor and what it needs, not the test suite (./run.sh test builds that)
    exec build/release/bin/phong-editor "$@"
    ;;
  test)
    third_party/install-deps.sh
    # The npm packages the export checks read with (tests/js/README.md), exactly as locked.
    npm ci --prefix tests/js --no-audit --no-fund --loglevel=error ||
      echo "run.sh: npm ci failed (no npm registry?): the three.js export checks will report as skipped" >&2
    for preset in release asan fuzz; do
      echo "== $preset build =="
      build "$preset"
      ctest --preset "$preset" -j"$jobs"
    done
    ;;
  fuzz)
    seconds=${2:-300}
    third_party/install-deps.sh
    build fuzz
    for target in session preset scene property_path obj mtl gltf export environment texture_image window_files; do
      echo "== fuzz $target, $seconds s =="
      tests/fuzz/run_fuzz_target.sh "build/fuzz/tests/fuzz/${target}_fuzz" "tests/fuzz/corpus/$target" "$seconds" \
        build/fuzz/artifacts
    done
    ;;
  *)
    echo "usage: ./run.sh editor [FILE] | ./run.sh test | ./run.sh fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
