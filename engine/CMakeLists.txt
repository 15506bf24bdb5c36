# engine: no window system. Math, scene graph, the animation runtime (sampling), the editable animation and its
# files, image I/O, Vulkan rendering.
add_library(keyframer_engine STATIC
  math/rigtform.cpp
  math/arcball.cpp
  math/two_bone_ik.cpp
  scene/scene_graph.cpp
  scene/robot_scene.cpp
  scene/gltf_nodes.cpp
  scene/gltf_scene.cpp
  scene/scene.cpp
  runtime/animation_snapshot.cpp
  runtime/segment_timing.cpp
  runtime/sampler.cpp
  runtime/rig_sampler.cpp
  runtime/playback_clock.cpp
  runtime/playback_range.cpp
  runtime/frame.cpp
  anim/keyframe_list.cpp
  anim/motion.cpp
  anim/gltf_import.cpp
  anim/pose.cpp
  anim/animation_file.cpp
  anim/animation_parse.cpp
  anim/animation_json.cpp
  image/png.cpp
  image/decode.cpp
  image/compare.cpp
  render/vk_check.cpp
  render/vk_handle.cpp
  render/context.cpp
  render/submitter.cpp
  render/commands.cpp
  render/resources.cpp
  render/projection.cpp
  render/geometry.cpp
  render/pipeline_builder.cpp
  render/renderer.cpp
  render/offscreen.cpp
  cli/command_line.cpp
  io/child_process.cpp
  io/file_io.cpp
)
target_include_directories(keyframer_engine PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # engine/io/child_process.cpp reads a child's stderr on a thread
target_link_libraries(keyframer_engine PUBLIC glm::glm Vulkan::Vulkan Threads::Threads PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson PNG::PNG JPEG::JPEG
  TinyGLTF::TinyGLTF
  keyframer_shader_headers keyframer_warnings)
target_compile_definitions(keyframer_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
# RigSampler's loop over a rig's nodes picks values by selects; GCC turns a select into a branch (and gives up
# vectorizing) while it must keep floating-point traps exact. Keyframer never unmasks a trap; the values computed
# are the same bits either way (tests/unit/rig_sampler_test.cpp compares them with playback's).
set_source_files_properties(runtime/rig_sampler.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
