# engine: no window system. Math, scene graph, animation, image I/O, Vulkan rendering.
add_library(keyframer_engine STATIC
  math/rigtform.cpp
  math/arcball.cpp
  scene/scene_graph.cpp
  scene/robot_scene.cpp
  anim/frame.cpp
  anim/keyframe_list.cpp
  anim/interpolator.cpp
  anim/playback_clock.cpp
  anim/animation_file.cpp
  anim/animation_parse.cpp
)
target_include_directories(keyframer_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(keyframer_engine PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json keyframer_warnings)
target_compile_definitions(keyframer_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
