# editor: the person's side. The core knows no window system; the app wires it to a window or a script.
add_library(keyframer_editor STATIC
  editor.cpp
  manipulation.cpp
  script_runner.cpp
)
target_link_libraries(keyframer_editor PUBLIC keyframer_engine PRIVATE keyframer_warnings)

add_executable(keyframer app/main.cpp)
target_link_libraries(keyframer PRIVATE keyframer_editor keyframer_warnings)
set_target_properties(keyframer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
