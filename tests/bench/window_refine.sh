#!/usr/bin/env bash
# How long a still view takes to refine in the window (viewport_renderer.h), under Xvfb: the
# editor opens a model (the Stanford bunny by default) at 1320x820, xdotool toggles the View
# panel's "light markers" five times, 3 s apart (each a changed view: the plain frame, then the
# jittered ones), and the editor's --frame-log gives every frame. Prints, per toggle, the frames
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
: > "$home/clicks"
for _ in 1 2 3 4 5; do
  # The View panel's "light markers" checkbox of the default layout at 1320x820.
  xdotool mousemove 1037 175
  sleep 0.3
  date +%s.%N >> "$home/clicks"
  xdotool click 1
  sleep 3
done
quit_editor $editor_pid
[ -n "${KEEP_LOG:-}" ] && cp "$home/frames.csv" "$KEEP_LOG"
python3 - "$home/frames.csv" "$home/clicks" <<'PY'
import statistics, sys
frames = [tuple(map(float, l.split(","))) for l in open(sys.argv[1]).read().split("\n")[1:] if l]
clicks = [float(l) for l in open(sys.argv[2]).read().split()]
# The log's times count from the editor's first frame; the clicks' from the epoch. Each click's
# first frame is the first that starts after it: the offset is found from the first click.
print("| toggle | frames | converged after (ms) | frames in the second before |")
print("|---:|---:|---:|---:|")
times = []
previous_end = None
for k, c in enumerate(clicks):
    # The frames of this toggle: those after the gap that precedes it, up to the next gap of 0.5 s.
    starts = [i for i, (t, ms) in enumerate(frames) if previous_end is None or t > previous_end + 0.5]
    if not starts: break
    i = starts[0]
    run = [frames[i]]
    while i + 1 < len(frames) and frames[i + 1][0] - (frames[i][0] + frames[i][1] / 1000) < 0.5:
        i += 1
        run.append(frames[i])
    before = sum(1 for t, ms in frames if run[0][0] - 1.0 < t < run[0][0]) if previous_end is not None else 0
    previous_end = run[-1][0] + run[-1][1] / 1000
    if k == 0 and frames[0] is run[0]:
        continue
    ms = (previous_end - run[0][0]) * 1000
    times.append(ms)
    print(f"| {len(times)} | {len(run)} | {ms:.0f} | {before} |")
if times:
    print(f"\nmedian: {statistics.median(times):.0f} ms from a change to the converged image")
PY
