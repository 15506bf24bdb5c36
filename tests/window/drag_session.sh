# Sourced by the window tests that drive the mouse (timeline, curve handle, IK): one editor window under Xvfb, both
# stopped by their pids on exit whatever happens.
. "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"
app=""
cleanup() { [ -n "$app" ] && kill "$app" 2>/dev/null; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null; wait 2>/dev/null; }
trap cleanup EXIT

# open_window KEYFRAMER LOG ARGS...: starts Xvfb and the editor with ARGS (its output in LOG), waits for its window
# and focuses it; the editor's pid in $app, its window in $wid.
open_window() {
  local keyframer=$1 log=$2
  shift 2
  start_xvfb || return 1
  "$keyframer" "$@" >"$log" 2>&1 &
  app=$!
  wid=$(timeout 30 xdotool search --sync --name '^Keyframer' | head -1)
  [ -n "$wid" ] || { echo "the window never appeared"; cat "$log"; return 1; }
  xdotool windowfocus --sync "$wid"
  sleep 0.5
}

# open_on_wave KEYFRAMER SRC NAME: a copy of the wave sample as NAME.json (its log NAME.log), opened in the editor
# window with autosave off (open_window).
open_on_wave() {
  rm -f "$3.json" "$3.log"
  cp "$2/assets/animations/wave.json" "$3.json"
  open_window "$1" "$3.log" --load "$3.json" --autosave 0
}

# press_and_move X Y ["X Y" ...]: presses the left button at (X, Y) in the window and moves through the points,
# 0.1 s apart; the button stays down (xdotool mouseup 1 releases it).
press_and_move() {
  xdotool mousemove --window "$wid" "$1" "$2" mousedown 1
  sleep 0.3
  shift 2
  local p
  for p in "$@"; do
    # shellcheck disable=SC2086
    xdotool mousemove --window "$wid" $p
    sleep 0.1
  done
  sleep 0.2
}

# wait_for_line LOG TEXT: waits up to 10 s for the editor to print TEXT (a fixed string) into LOG, the sign that
# the keys or the click before it were handled; says so and fails when it never comes.
wait_for_line() {
  local _
  for _ in $(seq 100); do grep -qF -- "$2" "$1" && return 0; sleep 0.1; done
  echo "waited 10 s for '$2' in $1"
  return 1
}

# finish_session LOG WROTE KEYS...: types KEYS (the last one Escape), waits for the editor to end, and checks what
# every drag test checks at the end: exit status 0, the line WROTE in LOG, no validation error. $fail is 0 or 1.
finish_session() {
  local log=$1 wrote=$2
  shift 2
  xdotool key --delay 100 "$@"
  wait_for_exit
  fail=0
  [ "$rc" -eq 0 ] || { echo "exit status $rc"; fail=1; }
  grep -qF -- "$wrote" "$log" || { echo "no line '$wrote'"; fail=1; }
  if grep -q "validation error" "$log"; then echo "validation errors"; fail=1; fi
}

# wait_for_exit: waits up to 10 s for the editor to end (after Esc); its exit status in $rc.
wait_for_exit() {
  for _ in $(seq 100); do kill -0 "$app" 2>/dev/null || break; sleep 0.1; done
  wait "$app"
  rc=$?
  app=""
}
