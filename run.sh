#!/usr/bin/env bash
# The README's two commands:
#   ./run.sh editor [FILE]  installs what is missing, builds (release) and starts the editor
#   ./run.sh test           installs what is missing, builds release and ASan+UBSan, runs ctest on both
set -euo pipefail
cd "$(dirname "$0")"
jobs=$(nproc 2>/dev/null || echo 2)

build() { # preset
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j"$jobs"
}

case "${1:-}" in
  editor)
    shift
    third_party/install-deps.sh
    build release
    exec build/release/bin/phong-editor "$@"
    ;;
  test)
    third_party/install-deps.sh
    for preset in release asan; do
      echo "== $preset build =="
      build "$preset"
      ctest --preset "$preset" -j"$jobs"
    done
    ;;
  *)
    echo "usage: ./run.sh editor [FILE] | ./run.sh test" >&2
    exit 2
    ;;
esac
