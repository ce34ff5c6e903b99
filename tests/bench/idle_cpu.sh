#!/usr/bin/env bash
# Idle cost of the editor window: the CPU seconds (user + system) it uses between 2 s and 12 s
# after start with no input, under Xvfb. The ideal is 0; the aim is under 0.05 s.
#   tests/bench/idle_cpu.sh [path/to/phong-editor]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
display=:$((200 + $$ % 100))
home=$(mktemp -d)
Xvfb "$display" -screen 0 1400x900x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $editor_pid $xvfb 2>/dev/null; wait 2>/dev/null; rm -rf "$home"' EXIT
sleep 1
DISPLAY=$display XDG_CONFIG_HOME=$home XDG_DATA_HOME=$home XDG_STATE_HOME=$home "$editor" --fresh &
editor_pid=$!
ticks() { awk '{ print $14 + $15 }' "/proc/$editor_pid/stat"; }
hz=$(getconf CLK_TCK)
sleep 2
start=$(ticks)
sleep 10
end=$(ticks)
awk -v s="$start" -v e="$end" -v hz="$hz" 'BEGIN { printf "idle CPU from 2 s to 12 s: %.3f s (ideal 0, aim < 0.05)\n", (e - s) / hz }'
