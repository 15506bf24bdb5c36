# Sourced by the scripts: force Mesa's software Vulkan driver (lavapipe) unless told otherwise.
if [ "${KEYFRAMER_USE_SYSTEM_VULKAN:-0}" != 1 ]; then
  export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
  export VK_ICD_FILENAMES=$VK_DRIVER_FILES
fi
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/keyframer-runtime-$(id -u)}
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
