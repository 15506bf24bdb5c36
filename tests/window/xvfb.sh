# Sourced by the window tests. start_xvfb FIRST LAST: finds a free display number in FIRST..LAST, starts Xvfb on
# it (its pid in $xvfb, its output in xvfb.log), exports DISPLAY and waits until the server answers. The caller
# stops it by that pid (a trap), whatever happens.
start_xvfb() {
  local n display=""
  for n in $(seq "$1" "$2"); do
    if [ ! -e /tmp/.X11-unix/X$n ] && [ ! -e /tmp/.X$n-lock ]; then display=$n; break; fi
  done
  [ -n "$display" ] || { echo "no free X display number in $1..$2"; return 1; }
  Xvfb :$display -screen 0 1024x768x24 -nolisten tcp >xvfb.log 2>&1 &
  xvfb=$!
  export DISPLAY=:$display
  for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done
}
