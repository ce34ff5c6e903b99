#!/usr/bin/env bash
# How long a still view takes to refine in the window (viewport_renderer.h), under Xvfb: the
# editor opens a model (the Stanford bunny by default) at 1320x820, xdotool toggles the View
# panel's "light markers" five times, 3 s apart (each a changed view: the plain frame, then the
# jittered ones), the pointer resting on it, and the editor's --frame-log gives every frame. Prints, per toggle, the frames
# drawn and the time from the toggle's first frame to the end of the last, then the median; and
# whether any frame was drawn in the last second before each toggle (an idle, converged window
# draws none). A benchmark, not a test (it needs xdotool: apt-get install xdotool).
#   tests/bench/window_refine.sh [path/to/phong-editor] [model.obj]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
model=${2:-$here/../../../shared/models/stanford-bunny.obj}
[ -f "$model" ] || { echo "no model at $model" >&2; exit 2; }
source "$here/xvfb_window.sh"
start_xvfb 400
XDG_CONFIG_HOME=$home XDG_DATA_HOME=$home XDG_STATE_HOME=$home \
  "$editor" --fresh "$model" --window-size 1320x820 --frame-log "$home/frames.csv" &
editor_pid=$!
sleep 6 # start, load, first frames, the first refinement
# The View panel's "light markers" checkbox of the default layout at 1320x820. The pointer goes
# there once and stays: a move's hover frames would otherwise join the click's and be counted.
xdotool mousemove 1037 175
sleep 3
for _ in 1 2 3 4 5; do
  xdotool click 1
  sleep 3
done
quit_editor $editor_pid
[ -n "${KEEP_LOG:-}" ] && cp "$home/frames.csv" "$KEEP_LOG"
python3 - "$home/frames.csv" <<'PY'
import statistics, sys
frames = [tuple(map(float, l.split(","))) for l in open(sys.argv[1]).read().split("\n")[1:] if l]
# Runs of frames with less than 0.5 s between one's end and the next's start: the start-up, the
# pointer's move onto the checkbox (its hover frames), then one run per toggle.
runs = [[frames[0]]]
for f in frames[1:]:
    last = runs[-1][-1]
    if f[0] - (last[0] + last[1] / 1000) < 0.5:
        runs[-1].append(f)
    else:
        runs.append([f])
print("| toggle | frames | converged after (ms) | frames in the second before |")
print("|---:|---:|---:|---:|")
times = []
for k, run in enumerate(runs[2:7], 1): # the five toggles (File > Quit's clicks come after)
    before = sum(1 for t, ms in frames if run[0][0] - 1.0 < t < run[0][0])
    ms = (run[-1][0] + run[-1][1] / 1000 - run[0][0]) * 1000
    times.append(ms)
    print(f"| {k} | {len(run)} | {ms:.0f} | {before} |")
if times:
    print(f"\nmedian: {statistics.median(times):.0f} ms from a change to the converged image")
PY
