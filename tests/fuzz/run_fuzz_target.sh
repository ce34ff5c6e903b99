#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS over its seed corpus (tests/fuzz/corpus/NAME, read-only:
# new inputs go to a temporary folder) and prints libFuzzer's final statistics.
#   run_fuzz_target.sh TARGET_BINARY CORPUS_DIR SECONDS [ARTIFACT_DIR] [MAX_LEN]
# MAX_LEN (default 65536 bytes) is the largest input libFuzzer makes.
# A crash, a leak, a timeout (10 s for one input) or running out of memory (2 GiB) exits non-zero
# and leaves the input in ARTIFACT_DIR (default: the working folder): add it to the corpus as a
# regression fixture once fixed.
set -euo pipefail
binary=$1 corpus=$2 seconds=$3 artifacts=${4:-.} max_len=${5:-65536}
mkdir -p "$artifacts"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/phong-fuzz-XXXXXX")
trap 'rm -rf "$scratch"' EXIT
"$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 \
  -artifact_prefix="$artifacts/$(basename "$binary")-" "$scratch" "$corpus" 2>"$scratch.log" || {
  status=$?
  tail -60 "$scratch.log"
  rm -f "$scratch.log"
  exit $status
}
grep -E "^(stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb|#[0-9]+.*DONE)" "$scratch.log" || true
rm -f "$scratch.log"
