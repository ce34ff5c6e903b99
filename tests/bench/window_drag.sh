#!/usr/bin/env bash
# The window's frame times while a slider is dragged, under Xvfb: the editor opens a model
# (the Stanford bunny by default) at 1320x820, xdotool drags the Material panel's kd slider across
# over about 3 s, and the editor's --frame-log gives every frame's time. Prints the frames drawn
# during the drag, frames per second, and the median, 95th percentile and longest frame.
# A benchmark, not a test (it needs xdotool: apt-get install xdotool).
#   tests/bench/window_drag.sh [path/to/phong-editor] [model.obj]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
model=${2:-$here/../../../shared/models/stanford-bunny.obj}
[ -f "$model" ] || { echo "no model at $model" >&2; exit 2; }
source "$here/xvfb_window.sh"
start_xvfb 300
# KEEP_LOG=FILE keeps the frame log.
trap 'kill $xvfb 2>/dev/null; wait 2>/dev/null; [ -n "${KEEP_LOG:-}" ] && cp "$home/frames.csv" "$KEEP_LOG"; rm -rf "$home"' EXIT
XDG_CONFIG_HOME=$home XDG_DATA_HOME=$home XDG_STATE_HOME=$home \
  "$editor" --fresh "$model" --window-size 1320x820 --frame-log "$home/frames.csv" &
editor_pid=$!
sleep "${SETTLE:-6}" # start, load, first frames (SETTLE=seconds for a large model)
# The kd slider of the default layout at 1320x820 (the Material panel, left column).
y=363
xdotool mousemove 40 $y mousedown 1
drag_start=$(date +%s.%N)
for x in $(seq 40 4 220); do xdotool mousemove "$x" $y; sleep 0.06; done
xdotool mouseup 1
drag_end=$(date +%s.%N)
sleep 1
quit_editor $editor_pid
python3 - "$home/frames.csv" "$drag_start" "$drag_end" <<'PY'
import sys
rows = [tuple(map(float, l.split(","))) for l in open(sys.argv[1]).read().split("\n")[1:] if l]
# The log's times count from the loop's start; the drag's from the clock: take the frames drawn
# in the busiest 3 s stretch, which is the drag (the editor is idle before and after).
duration = float(sys.argv[3]) - float(sys.argv[2])
best = []
for i, (t, _) in enumerate(rows):
    window = [r for r in rows[i:] if r[0] < t + duration]
    if len(window) > len(best): best = window
ms = sorted(r[1] for r in best)
if not ms: sys.exit("no frames during the drag")
pick = lambda q: ms[min(len(ms) - 1, int(q * len(ms)))]
print("| frames during the %.1f s drag | frames/s | median ms | p95 ms | longest ms |" % duration)
print("|---:|---:|---:|---:|---:|")
print("| %d | %.1f | %.1f | %.1f | %.1f |" % (len(ms), len(ms) / duration, pick(0.5), pick(0.95), ms[-1]))
PY
