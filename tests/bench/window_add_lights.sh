#!/usr/bin/env bash
# The window's longest frame when a light is added, as a new user on a new machine meets it
# (Mesa's shader cache off): the editor starts on its two-light sphere under Xvfb, xdotool clicks
# Add light 31 times (to 33 lights), and the --frame-log gives each frame's time. Prints the
# longest frame after each click that crosses a power of two (the 3rd, 5th, 9th, 17th and 33rd
# light compile a program) and the median of the longest frames after the other clicks.
# A benchmark, not a test (it needs xdotool).
#   tests/bench/window_add_lights.sh [path/to/phong-editor]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
source "$here/xvfb_window.sh"
start_xvfb 400
MESA_SHADER_CACHE_DISABLE=true XDG_CONFIG_HOME=$home XDG_DATA_HOME=$home XDG_STATE_HOME=$home \
  "$editor" --fresh --window-size 1320x820 --frame-log "$home/frames.csv" &
editor_pid=$!
sleep 6
for _ in $(seq 31); do xdotool mousemove 38 634 click 1; sleep 0.8; done # Lighting > Add light
quit_editor $editor_pid
python3 - "$home/frames.csv" <<'PY'
import sys, statistics
rows = [tuple(map(float, l.split(","))) for l in open(sys.argv[1]).read().split("\n")[1:] if l]
# Bursts of frames, split where the window was idle for 0.4 s or more (it blocks between inputs).
bursts, last_end = [], -1.0
for t, ms in rows:
    if t - last_end > 0.4: bursts.append([])
    bursts[-1].append(ms)
    last_end = t + ms / 1000.0
clicks = bursts[-33:-2] # the last two are File and Quit; before them, the 31 clicks
if len(clicks) != 31: sys.exit("found %d bursts of frames, expected the 31 clicks and more" % len(bursts))
longest = {3 + i: max(b) for i, b in enumerate(clicks)}
crossing = [3, 5, 9, 17, 33]
print("| light added | " + " | ".join("%dth" % n if n > 3 else "3rd" for n in crossing) + " | any other (median) |")
print("|---|" + "---:|" * (len(crossing) + 1))
others = statistics.median(v for n, v in longest.items() if n not in crossing)
print("| longest frame, ms | " + " | ".join("%.0f" % longest[n] for n in crossing) + " | %.0f |" % others)
PY
