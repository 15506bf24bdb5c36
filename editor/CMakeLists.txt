# editor: the person's side. The core knows no window system; the app wires it to a window or a script.
add_library(keyframer_editor STATIC
  editor.cpp
  editor_undo.cpp
  editor_timing.cpp
  editor_files.cpp
  editor_poses.cpp
  editor_motion.cpp
  editor_ik.cpp
  editor_bones.cpp
  manipulation.cpp
  script_runner.cpp
  timeline.cpp
)
target_link_libraries(keyframer_editor PUBLIC keyframer_engine PRIVATE keyframer_warnings)

pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# The window app: GLFW and Dear ImGui live here only (never in engine/ or the editor core).
# keyframer_app is everything but main(), so tests can reach the swapchain's and the HUD's code too.
find_package(X11 REQUIRED)  # Xlib and MIT-SHM (Xext), for the x11-shm presenter
add_library(keyframer_app STATIC app/window_app.cpp app/swapchain.cpp app/swapchain_presenter.cpp
  app/x11_shm_presenter.cpp app/hud.cpp app/hud_overlay.cpp app/renderdoc_hook.cpp)
target_link_libraries(keyframer_app PUBLIC keyframer_editor PkgConfig::IMGUI PkgConfig::GLFW3 X11::X11 X11::Xext ${CMAKE_DL_LIBS}
  PRIVATE keyframer_warnings)
target_include_directories(keyframer_app SYSTEM PUBLIC /usr/include/imgui/backends)
add_executable(keyframer app/main.cpp)
target_link_libraries(keyframer PRIVATE keyframer_app keyframer_warnings)
set_target_properties(keyframer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
