# Sourced by the one-case-per-run command-line tests (hostile_cli.sh, export_cli.sh), called as
#   SCRIPT CASE PHONG_EDITOR TESTS_DIR
# Sets case_name, editor and tests, moves into a temporary folder of its own (gone at exit; a case
# never touches a path outside it) and defines the checks every case uses.
set -uo pipefail
case_name=$1 editor=$2 tests=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/phong-cli-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() { printf 'FAIL %s: %b\n' "$case_name" "$*" >&2; exit 1; }
# run CODE ARGS...: runs the editor (at most $run_seconds s, 20 unless the case says: a hang is a
# failure), checks the exit code.
run_seconds=${run_seconds:-20}
run() {
  local want=$1; shift
  timeout "$run_seconds" "$editor" "$@" >out.txt 2>err.txt
  code=$?
  [ "$code" -eq 124 ] && fail "hung: $*"
  [ "$code" -eq "$want" ] || fail "exit $code, expected $want: $*\n$(cat out.txt err.txt)"
}
expect_err() { grep -qE -- "$1" err.txt || fail "stderr lacks '$1':\n$(cat err.txt)"; }
