# editor: the person's side. The core knows no window system and no Vulkan (the build checks both); the app wires
# it to a window or a script.
keyframer_layer(editor FOLDER editor NO_VULKAN LAYERS anim render cli
  SOURCES editor.cpp editor_undo.cpp editor_timing.cpp editor_files.cpp editor_poses.cpp editor_motion.cpp
          editor_ik.cpp editor_keys.cpp editor_bones.cpp manipulation.cpp script_runner.cpp timeline.cpp display_names.cpp)

pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# The window app: GLFW and Dear ImGui live here only (never in engine/ or the editor core).
# keyframer_app is everything but main(), so tests can reach the swapchain's and the HUD's code too.
find_package(X11 REQUIRED)  # Xlib and MIT-SHM (Xext), for the x11-shm presenter
keyframer_layer(app FOLDER editor/app LAYERS editor
  PUBLIC PkgConfig::IMGUI PkgConfig::GLFW3 X11::X11 X11::Xext ${CMAKE_DL_LIBS}
  SOURCES app/window_app.cpp app/swapchain.cpp app/swapchain_presenter.cpp app/x11_shm_presenter.cpp app/hud.cpp
          app/hud_overlay.cpp app/renderdoc_hook.cpp)
target_include_directories(keyframer_app SYSTEM PUBLIC /usr/include/imgui/backends)
keyframer_program(keyframer SOURCES app/main.cpp LIBS keyframer_app)
