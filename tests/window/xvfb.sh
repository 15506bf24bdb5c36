# Sourced by the window tests and benchmarks. start_xvfb [XVFB_ARGS...]: starts Xvfb with any further arguments on
# a display number it picks itself (-displayfd: the server takes the first free one, so tests running side by side
# never share a server), its pid in $xvfb and its output in xvfb.log; exports DISPLAY and waits until the server
# answers. The caller stops it by that pid (a trap), whatever happens. XVFB_SCREEN sets the screen (default
# 1024x768x24); where xdpyinfo is missing (the GPU machine), the server's socket appearing is the sign.
start_xvfb() {
  local number
  number=$(mktemp)  # tests in one folder run side by side: each its own file
  Xvfb -displayfd 3 -screen 0 "${XVFB_SCREEN:-1024x768x24}" -nolisten tcp "$@" 3>"$number" >xvfb.log 2>&1 &
  xvfb=$!
  for _ in $(seq 100); do [ -s "$number" ] && break; sleep 0.1; done
  [ -s "$number" ] || { echo "Xvfb did not start:"; cat xvfb.log; rm -f "$number"; return 1; }
  export DISPLAY=:$(head -1 "$number")
  rm -f "$number"
  if command -v xdpyinfo >/dev/null; then
    for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done
  else
    for _ in $(seq 50); do [ -S "/tmp/.X11-unix/X${DISPLAY#:}" ] && break; sleep 0.1; done
  fi
}
