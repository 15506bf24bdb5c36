# editor: the person's side. The core knows no window system; the app wires it to a window or a script.
add_library(keyframer_editor STATIC
  editor.cpp
  manipulation.cpp
  script_runner.cpp
)
target_link_libraries(keyframer_editor PUBLIC keyframer_engine PRIVATE keyframer_warnings)

pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# The window app: GLFW and Dear ImGui live here only (never in engine/ or the editor core).
add_executable(keyframer app/main.cpp app/window_app.cpp app/swapchain.cpp app/hud.cpp app/hud_overlay.cpp app/renderdoc_hook.cpp)
target_link_libraries(keyframer PRIVATE keyframer_editor PkgConfig::GLFW3 PkgConfig::IMGUI ${CMAKE_DL_LIBS} keyframer_warnings)
target_include_directories(keyframer SYSTEM PRIVATE /usr/include/imgui/backends)
set_target_properties(keyframer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
