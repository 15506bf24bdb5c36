# engine: no window system. One library per folder, each linked to the layers below it that it uses; the build
# checks every include against these lists (cmake/KeyframerLayers.cmake), so a wrong one fails here:
#   math     RigTForm, slerp, the arcball, two-bone IK
#   io       files, child processes
#   image    PNG and JPEG in and out, the golden comparison           (io)
#   scene    the scene graph, the robots, a glTF file's scene          (math, io, image)
#   runtime  what playback reads: frames, snapshots, timing, sampling (math)
#   anim     the editable animation, its files, glTF import, motion   (runtime, scene)
#   mocap    motion capture in: BVH, FBX, retargeting, key reduction  (anim)
#   render   Vulkan                                                    (scene)
#   cli      command lines, exit statuses: no Vulkan                   (render's device.h, scene)
find_package(Threads REQUIRED)  # engine/io/child_process.cpp reads a child's stderr on a thread

keyframer_layer(math FOLDER engine/math NO_VULKAN PUBLIC glm::glm
  SOURCES math/rigtform.cpp math/arcball.cpp math/two_bone_ik.cpp)
target_compile_definitions(keyframer_math PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

keyframer_layer(io FOLDER engine/io NO_VULKAN PUBLIC Threads::Threads
  SOURCES io/child_process.cpp io/file_io.cpp)

keyframer_layer(image FOLDER engine/image NO_VULKAN LAYERS io PRIVATE PNG::PNG JPEG::JPEG
  SOURCES image/png.cpp image/decode.cpp image/compare.cpp)

keyframer_layer(scene FOLDER engine/scene NO_VULKAN LAYERS math io image PRIVATE TinyGLTF::TinyGLTF
  SOURCES scene/scene_graph.cpp scene/robot_scene.cpp scene/gltf_nodes.cpp scene/gltf_scene.cpp scene/scene.cpp)

keyframer_layer(runtime FOLDER engine/runtime NO_VULKAN LAYERS math
  SOURCES runtime/animation_snapshot.cpp runtime/segment_timing.cpp runtime/sampler.cpp
          runtime/playback_clock.cpp runtime/playback_range.cpp runtime/frame.cpp)
# The Sampler's loops over a rig's nodes pick values by selects; GCC turns a select into a branch (and gives up
# vectorizing) while it must keep floating-point traps exact. Keyframer never unmasks a trap; the values computed
# are the same bits either way (tests/unit/engine/runtime/sampler_test.cpp compares them with the snapshot's).
set_source_files_properties(runtime/sampler.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

keyframer_layer(anim FOLDER engine/anim NO_VULKAN LAYERS runtime scene
  PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson TinyGLTF::TinyGLTF
  SOURCES anim/keyframe_list.cpp anim/motion.cpp anim/gltf_import.cpp anim/pose.cpp anim/animation_file.cpp
          anim/animation_parse.cpp anim/animation_json.cpp anim/scene_frame.cpp)

keyframer_layer(mocap FOLDER engine/mocap NO_VULKAN LAYERS anim
  PRIVATE nlohmann_json::nlohmann_json ${KEYFRAMER_ASSIMP_LIBRARY}
  SOURCES mocap/motion_take.cpp mocap/bvh.cpp mocap/fbx.cpp mocap/retarget.cpp mocap/key_reduction.cpp
          mocap/mocap_import.cpp)

keyframer_layer(render FOLDER engine/render LAYERS scene PUBLIC Vulkan::Vulkan PRIVATE keyframer_shader_headers
  SOURCES render/vk_check.cpp render/vk_handle.cpp render/context.cpp render/submitter.cpp render/commands.cpp
          render/resources.cpp render/projection.cpp render/geometry.cpp render/pipeline_builder.cpp
          render/renderer.cpp render/offscreen.cpp render/descriptors.cpp render/gpu_mesh.cpp render/panel_fill.cpp)

keyframer_layer(cli FOLDER engine/cli NO_VULKAN LAYERS render scene io SOURCES cli/command_line.cpp)

# Everything the engine has but motion capture (keyframer-import links keyframer_mocap too), for a program that
# uses all of it.
add_library(keyframer_engine INTERFACE)
target_link_libraries(keyframer_engine INTERFACE keyframer_anim keyframer_render keyframer_cli)
