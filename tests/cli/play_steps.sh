# Sourced by the three.js tests. play_steps STEP...: writes play.kfs, a script that reads the animation file, plays
# it and writes the pose at each STEP (ascending) to pSTEP.json; and sets `checks` to the STEP:pSTEP.json arguments
# of tools/gltf/three_play.mjs.
play_steps() {
  local script="key i
key y" at=0 k
  checks=()
  for k in "$@"; do
    script+="
tick $((k - at))
pose p$k.json"
    at=$k
    checks+=("$k:p$k.json")
  done
  printf '%s\n' "$script" >play.kfs
}
