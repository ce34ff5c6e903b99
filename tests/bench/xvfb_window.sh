# Sourced by the window benchmarks: an Xvfb server of its own and a temporary home for the
# editor (both gone at exit), and the clicks that quit it at the default 1320x820 layout (Xvfb
# has no window manager to give keys focus, so File > Quit is clicked).
#   start_xvfb BASE       display :BASE + (pid % 100); sets $home and exports DISPLAY
#   quit_editor PID       File > Quit, then waits for the editor
command -v xdotool >/dev/null || { echo "needs xdotool: apt-get install xdotool" >&2; exit 2; }
start_xvfb() {
  local display=:$(($1 + $$ % 100))
  home=$(mktemp -d)
  Xvfb "$display" -screen 0 1400x900x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  trap 'kill $xvfb 2>/dev/null; wait 2>/dev/null; rm -rf "$home"' EXIT
  sleep 1
  export DISPLAY=$display
}
quit_editor() {
  xdotool mousemove 20 8 click 1
  sleep 0.8
  xdotool mousemove 25 140 click 1
  wait "$1" || true
}
