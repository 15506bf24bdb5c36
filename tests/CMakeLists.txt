# The unit tests, laid out as the source is (tests/unit/engine/math/ tests engine/math/, and so on).
add_executable(keyframer_unit_tests
  unit/editor/autosave_test.cpp
  unit/editor/dope_sheet_test.cpp
  unit/editor/editor_gltf_test.cpp
  unit/editor/editor_rules_test.cpp
  unit/editor/editor_scene_test.cpp
  unit/editor/editor_state_test.cpp
  unit/editor/ik_editor_test.cpp
  unit/editor/keys_editor_test.cpp
  unit/editor/manipulation_test.cpp
  unit/editor/timeline_test.cpp
  unit/editor/timing_editor_test.cpp
  unit/editor/undo_test.cpp
  unit/engine/anim/animation_file_test.cpp
  unit/engine/anim/fuzz_corpus_test.cpp
  unit/engine/anim/gltf_import_test.cpp
  unit/engine/anim/keyframe_list_test.cpp
  unit/engine/anim/motion_test.cpp
  unit/engine/anim/pose_test.cpp
  unit/engine/cli/command_line_test.cpp
  unit/engine/image/decode_test.cpp
  unit/engine/mocap/bvh_test.cpp
  unit/engine/mocap/mocap_test.cpp
  unit/engine/math/arcball_test.cpp
  unit/engine/math/rigtform_test.cpp
  unit/engine/math/sincos_test.cpp
  unit/engine/math/two_bone_ik_test.cpp
  unit/engine/render/draw_batches_test.cpp
  unit/engine/render/eye_frustum_test.cpp
  unit/engine/render/wire_edges_test.cpp
  unit/engine/runtime/catmull_rom_test.cpp
  unit/engine/runtime/channels_test.cpp
  unit/engine/runtime/keyframe_test.cpp
  unit/engine/runtime/playback_test.cpp
  unit/engine/runtime/sampler_test.cpp
  unit/engine/runtime/timing_test.cpp
  unit/engine/scene/gltf_nodes_test.cpp
  unit/engine/scene/gltf_scene_test.cpp
  unit/engine/scene/scene_test.cpp
  unit/tools/compare/compare_test.cpp
  unit/tools/diff/anim_diff_test.cpp
  unit/tools/gltf/gltf_export_test.cpp
  unit/tools/gltf/scene_export_test.cpp
  unit/tools/render/manifest_test.cpp
)
target_link_libraries(keyframer_unit_tests PRIVATE keyframer_editor keyframer_mocap ${KEYFRAMER_ASSIMP_LIBRARY} keyframer_gltf keyframer_compare keyframer_batch keyframer_diff nlohmann_json::nlohmann_json PNG::PNG GTest::gtest_main
  keyframer_warnings)
target_include_directories(keyframer_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)  # the shared test headers
target_compile_definitions(keyframer_unit_tests PRIVATE KEYFRAMER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  KEYFRAMER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KEYFRAMER_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")
include(GoogleTest)
gtest_discover_tests(keyframer_unit_tests DISCOVERY_MODE PRE_TEST)

# Tests that touch Vulkan: always on lavapipe with the validation layer; any validation error fails them.
add_executable(keyframer_vulkan_tests
  render/golden_test.cpp
  render/reference_test.cpp
  render/picking_test.cpp
  render/validation_test.cpp
  render/batch_test.cpp
  render/scene_render_test.cpp
  render/instancing_test.cpp
  render/device_layer_test.cpp
)
target_link_libraries(keyframer_vulkan_tests PRIVATE keyframer_app keyframer_batch keyframer_compare GTest::gtest_main keyframer_warnings)
target_compile_definitions(keyframer_vulkan_tests PRIVATE
  KEYFRAMER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KEYFRAMER_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")
set(KEYFRAMER_LAVAPIPE_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/xdg-runtime"
  "KEYFRAMER_VALIDATE=1")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/xdg-runtime)
gtest_discover_tests(keyframer_vulkan_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")

# The command line: exit statuses and one-line messages (docs/manual.md, "Exit statuses").
set(cli ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set(kf $<TARGET_FILE:keyframer>)
set(cli_out ${PROJECT_BINARY_DIR}/test-output/cli)
file(MAKE_DIRECTORY ${cli_out})
function(keyframer_cli_test name rc regex)
  add_test(NAME cli.${name} COMMAND ${cli}/expect.sh ${rc} ${regex} ${ARGN} WORKING_DIRECTORY ${cli_out})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
endfunction()
# expect.sh itself: an output file left by an earlier run does not pass for a command that writes none.
add_test(NAME cli.expect_ignores_stale_files
         COMMAND sh -c "touch stale.out && ! '${cli}/expect.sh' 0 . --file stale.out -- true >/dev/null"
         WORKING_DIRECTORY ${cli_out})
keyframer_cli_test(unknown_option 2 "unknown option --bogus" -- ${kf} --bogus)
keyframer_cli_test(bad_size 2 "--size 0x10: expected WxH" -- ${kf} --headless --script x.kfs --size 0x10)
keyframer_cli_test(absurd_size 2 "--size 100000x100000: expected WxH" -- ${kf} --headless --script x.kfs --size 100000x100000)
keyframer_cli_test(size_not_a_size 2 "--size big: expected WxH" -- ${kf} --headless --script x.kfs --size big)
keyframer_cli_test(bad_autosave 2 "--autosave soon: expected whole seconds from 0 .off. to 86400" -- ${kf} --autosave soon)
keyframer_cli_test(headless_needs_script 2 "--headless needs --script" -- ${kf} --headless)
keyframer_cli_test(two_files 2 "more than one animation file" -- ${kf} a.json b.json)
keyframer_cli_test(bad_present 2 "--present mirror: expected auto, swapchain or x11-shm" -- ${kf} --present mirror)
keyframer_cli_test(present_needs_value 2 "--present needs a value" -- ${kf} --present)
keyframer_cli_test(bad_device_word 2 "--device gpu: expected auto, lavapipe or a device index" -- ${kf} --headless --script x.kfs --device gpu)
keyframer_cli_test(missing_script 1 "nope.kfs:0: cannot open the script" -- ${kf} --headless --script nope.kfs)
keyframer_cli_test(script_error 1 "bad_line.kfs:3: unknown command 'jump'" -- ${kf} --headless --script ${cli}/bad_line.kfs)
keyframer_cli_test(bad_device_index 3 "no Vulkan device matches --device 9" -- ${kf} --headless --script ${cli}/capture.kfs --device 9)
keyframer_cli_test(no_vulkan_device 3 "mesa-vulkan-drivers" -- env VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json ${kf} --headless --script ${cli}/capture.kfs)
keyframer_cli_test(headless_capture 0 "read 9 keyframes" --file ${cli_out}/cli_capture.png -- ${kf} --headless --script ${cli}/capture.kfs ${PROJECT_SOURCE_DIR}/assets/animations/wave.json --size 320x240)
keyframer_cli_test(bad_animation_refused 0 "bad_file.json: at nodes: expected 22 nodes, found 1" -- ${kf} --headless --script ${cli}/capture.kfs ${cli}/bad_file.json)
keyframer_cli_test(load_at_start 0 "read 9 keyframes from .*wave.txt" --file ${cli_out}/cli_loaded.json -- ${kf} --headless --load --script ${cli}/advance.kfs ${PROJECT_SOURCE_DIR}/assets/animations/wave.txt)

# The real window under Xvfb, typed into with xdotool.
set(window_out ${PROJECT_BINARY_DIR}/test-output/window)
file(MAKE_DIRECTORY ${window_out})
add_test(NAME window.xvfb_session COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh $<TARGET_FILE:keyframer>
         WORKING_DIRECTORY ${window_out})
set_tests_properties(window.xvfb_session PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
file(MAKE_DIRECTORY ${window_out}/swapchain)
add_test(NAME window.xvfb_session_swapchain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh
         $<TARGET_FILE:keyframer> --present swapchain WORKING_DIRECTORY ${window_out}/swapchain)
set_tests_properties(window.xvfb_session_swapchain PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
# What the window shows equals the capture, through the swapchain and through X11 shared memory.
add_test(NAME window.presenters COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/present_test.sh $<TARGET_FILE:keyframer>
         $<TARGET_FILE:keyframer-imgdiff> ${PROJECT_SOURCE_DIR} WORKING_DIRECTORY ${window_out})
set_tests_properties(window.presenters PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 180)

# keyframer-render's command line, its farm entry point, and the video pipe.
set(kfr $<TARGET_FILE:keyframer-render>)
set(wave ${PROJECT_SOURCE_DIR}/assets/animations/wave.json)
keyframer_cli_test(render_needs_out 2 "--out DIR is required" -- ${kfr} ${wave})
keyframer_cli_test(render_bad_frames 2 "--frames 5:99999: the animation has steps 0 to 720" -- ${kfr} ${wave} --out r --frames 5:99999)
keyframer_cli_test(render_bad_view 2 "--view top: expected sky, robot1 or robot2" -- ${kfr} ${wave} --out r --view top)
keyframer_cli_test(render_bad_part 2 "--part I/N: need 0 <= I < N" -- ${kfr} ${wave} --out r --part 3/3)
keyframer_cli_test(render_bad_file 1 "bad_file.json: at nodes: expected 22 nodes" -- ${kfr} ${cli}/bad_file.json --out r)
keyframer_cli_test(render_print_steps 0 "^721$" -- ${kfr} ${wave} --print-steps)
keyframer_cli_test(render_print_steps_looped 0 "^2160$" -- ${kfr} ${wave} --print-steps --loop 3)
keyframer_cli_test(render_bad_trail 2 "--trail robot3_head: not a node of the scene" -- ${kfr} ${wave} --out r --trail robot3_head)
keyframer_cli_test(render_bad_loop 2 "--loop: must be from 1 to 1000000" -- ${kfr} ${wave} --out r --loop 0)
keyframer_cli_test(render_no_ffmpeg 6 "--video needs ffmpeg on the PATH" -- env PATH=/nonexistent ${kfr} ${wave} --out r --video v.mp4)
keyframer_cli_test(render_bad_device_word 2 "--device gpu: expected auto, lavapipe or a device index" -- ${kfr} ${wave} --out r --device gpu)
keyframer_cli_test(render_unmakeable_folder 6 "keyframer-render: /proc/self/x: cannot create the folder" -- ${kfr} ${wave} --out /proc/self/x --frames 0:1)
# --video NAME: no shell between the name and ffmpeg; ffmpeg's failures (and its absence) are status 6, its reason.
add_test(NAME cli.render_video_names COMMAND ${cli}/video_names_test.sh ${kfr} ${wave} WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.render_video_names PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
# Every program: a wrong option is exit status 2 with that program's usage; --help its usage and 0.
add_test(NAME cli.every_program_wrong_option COMMAND ${cli}/wrong_option_test.sh ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.every_program_wrong_option PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
# No shell between a program and its input anywhere in the tree: no popen, no system (grep finds none: status 1;
# a grep that cannot run is status 2 and fails too).
add_test(NAME style.no_shell_calls
         COMMAND sh -c "grep -rnE '(^|[^_a-z.])(popen|system) *\\(' --include=*.cpp --include=*.h engine editor tools tests/unit tests/render tests/fuzz; test $? -eq 1"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The instance, the messenger and the device fail in turn through the fault hook: exit 3, one line, nothing left.
add_test(NAME cli.context_faults COMMAND ${cli}/context_faults_test.sh $<TARGET_FILE:keyframer> ${kfr} ${wave})
set_tests_properties(cli.context_faults PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
# One teardown path: VulkanContext::wait_idle (engine/render/vk_handle.cpp's wait_device_idle) is the only call of
# vkDeviceWaitIdle; and every presentation goes through the Submitter.
# The layers the build enforces: each folder's include rule, a wrong include refused with its line, and no Vulkan
# in a NO_VULKAN layer even through another header (cmake/KeyframerLayers.cmake).
add_test(NAME style.layers COMMAND ${cli}/layers_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CXX_COMPILER}
         ${KEYFRAMER_NO_VULKAN_DIR})
# One wait for the device (vkDeviceWaitIdle, in the device's owner) and two callers of it: the window's shutdown
# and a swapchain's recreation; everything else is retired by fence (Submitter::retire) or waits for its fence.
add_test(NAME style.one_device_wait
         COMMAND sh -c "test $(grep -rn 'vkDeviceWaitIdle(' --include=*.cpp --include=*.h engine editor tools | wc -l) -eq 1 && grep -q 'vkDeviceWaitIdle(' engine/render/vk_handle.cpp && test $(grep -rln 'vkQueuePresentKHR(' --include=*.cpp engine editor tools) = engine/render/submitter.cpp && test \"$(grep -rln 'wait_idle()' --include=*.cpp engine editor tools | sort | tr '\\n' ' ')\" = 'editor/app/swapchain.cpp editor/app/window_app.cpp ' && test $(grep -rn 'wait_idle()' --include=*.cpp engine editor tools | wc -l) -eq 2"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
keyframer_cli_test(render_range_and_sheet 0 "wrote steps 100 to 109" --file ${cli_out}/sheet.png -- ${kfr} ${wave} --out r --frames 100:110 --size 64x48 --contact-sheet sheet.png --interpolation catmull_rom)
keyframer_cli_test(render_video_pipe 0 "video bytes: 122880" -- ${cli}/fake_ffmpeg_test.sh ${kfr} ${wave})
# A render that fails part way ends ffmpeg and leaves no partial video; nor does an ffmpeg that fails.
add_test(NAME cli.video_partial COMMAND ${cli}/video_partial_test.sh ${kfr} ${wave} WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.video_partial PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 60)  # a leaked pipe end hangs it
# keyframer-compare's report in a real browser (Debian's chromium, headless).
add_test(NAME cli.compare_report_in_chromium
         COMMAND ${cli}/compare_report_test.sh $<TARGET_FILE:keyframer-compare> ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.compare_report_in_chromium PROPERTIES TIMEOUT 300)
keyframer_cli_test(compare_bad_tolerance 2 "--tolerance 300/255: expected N/255 with N from 0 to 255" -- $<TARGET_FILE:keyframer-compare> a b --tolerance 300/255)
keyframer_cli_test(compare_one_folder 2 "needs two folders" -- $<TARGET_FILE:keyframer-compare> a)
# --video with Debian's real ffmpeg, checked by ffprobe (the stand-in above stays for the pipe's bytes).
add_test(NAME cli.render_video_ffmpeg COMMAND ${cli}/ffmpeg_video_test.sh ${kfr} ${wave} WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.render_video_ffmpeg PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 300)
# tools/farm/slurm-render.sh as a job array on a real one-node Slurm cluster that the test starts and stops.
add_test(NAME cli.slurm_cluster_array_job COMMAND ${cli}/slurm_cluster_test.sh ${kfr} ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.slurm_cluster_array_job PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 400)
# The main job without a display (tools/run.sh's headless half): 721 frames, a contact sheet and an mp4, and where.
add_test(NAME cli.main_job_headless
         COMMAND sh -c "'${PROJECT_SOURCE_DIR}/tools/render_sample.sh' '${PROJECT_BINARY_DIR}' main-job --size 128x96 > main-job.log && grep -q '721 frames: .*/main-job/frames/' main-job.log && grep -q 'contact sheet (12 steps): .*/main-job/contact_sheet.png' main-job.log && grep -q 'video (60 frames a second): .*/main-job/wave.mp4' main-job.log && test -s main-job/contact_sheet.png && test -s main-job/wave.mp4 && test -f main-job/frames/frame_00720.png"
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.main_job_headless PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 300)
add_test(NAME cli.render_farm_parts COMMAND ${cli}/farm_test.sh ${kfr} ${PROJECT_SOURCE_DIR} 5 WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.render_farm_parts PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")

# keyframer-gltf: every sample's export (.glb and .gltf) through the Khronos glTF-Validator: zero errors; then
# the validated files imported again (keyframer-import) equal the sample at every playback step (keyframer-diff).
set(kfg $<TARGET_FILE:keyframer-gltf>)
set(kfi $<TARGET_FILE:keyframer-import>)
set(kfd $<TARGET_FILE:keyframer-diff>)
file(GLOB sample_animations ${PROJECT_SOURCE_DIR}/assets/animations/*.json ${PROJECT_SOURCE_DIR}/assets/animations/*.txt)
foreach(sample ${sample_animations})
  get_filename_component(stem ${sample} NAME)
  string(REPLACE "." "_" stem ${stem})
  # A sample of a scene of your own: imported back onto that scene.
  set(import_scene "")
  if(stem MATCHES "^mannequin_")
    set(import_scene "--scene '${PROJECT_SOURCE_DIR}/assets/characters/mannequin.glb'")
  endif()
  add_test(NAME gltf.validator.${stem}
           COMMAND sh -c "'${kfg}' '${sample}' -o ${stem}.glb && '${kfg}' '${sample}' -o ${stem}.gltf && node '${PROJECT_SOURCE_DIR}/tools/gltf/validate.cjs' ${stem}.glb ${stem}.gltf && '${kfi}' ${import_scene} ${stem}.glb -o ${stem}.back.json && '${kfi}' ${import_scene} ${stem}.gltf -o ${stem}.back2.json && '${kfd}' '${sample}' ${stem}.back.json >/dev/null && '${kfd}' '${sample}' ${stem}.back2.json >/dev/null"
           WORKING_DIRECTORY ${cli_out})
  # tools/setup.sh installs the validator into build/npm; validate.cjs exits non-zero on any error.
  set_tests_properties(gltf.validator.${stem} PROPERTIES ENVIRONMENT "KEYFRAMER_NPM=${PROJECT_SOURCE_DIR}/build/npm")
endforeach()
# Without the validator installed: one line naming the set-up script, no Node.js stack trace.
# Our export played by three.js (npm, installed by tools/setup.sh as the validator is): a Bezier ease, baked.
# A Blender action keyed bone by bone at different frames (tests/data/blender/make_keyed_bones.py made the .glb):
# imported with nulls exactly where Blender has no key, played equal to three.js.
add_test(NAME gltf.blender_keys COMMAND ${cli}/blender_keys_test.sh $<TARGET_FILE:keyframer> ${kfi} ${PROJECT_SOURCE_DIR})
set_tests_properties(gltf.blender_keys PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV};KEYFRAMER_NPM=${PROJECT_SOURCE_DIR}/build/npm")
# Keys of one node at a time made with K and the dope sheet on the mannequin, exported, played by three.js.
add_test(NAME gltf.threejs_keys COMMAND ${cli}/threejs_keys_test.sh $<TARGET_FILE:keyframer> ${kfg} ${kfd} ${PROJECT_SOURCE_DIR})
set_tests_properties(gltf.threejs_keys PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV};KEYFRAMER_NPM=${PROJECT_SOURCE_DIR}/build/npm")
add_test(NAME gltf.threejs_bezier COMMAND ${cli}/threejs_bezier_test.sh $<TARGET_FILE:keyframer> ${kfg} ${PROJECT_SOURCE_DIR})
set_tests_properties(gltf.threejs_bezier PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV};KEYFRAMER_NPM=${PROJECT_SOURCE_DIR}/build/npm")
keyframer_cli_test(gltf_validator_missing 2 "^validate.cjs: the Khronos glTF-Validator is not installed in /nonexistent. run tools/setup.sh$"
  -- env KEYFRAMER_NPM=/nonexistent node ${PROJECT_SOURCE_DIR}/tools/gltf/validate.cjs x.glb)
# Each sample is what its script makes with the editor, byte for byte (assets/animations/make_*.kfs).
foreach(sample wave walk flyaround wave_mirrored)
  add_test(NAME samples.${sample}_is_what_its_script_makes
           COMMAND sh -c "'$<TARGET_FILE:keyframer>' --headless --script '${PROJECT_SOURCE_DIR}/assets/animations/make_${sample}.kfs' regen_${sample}.json >/dev/null && cmp regen_${sample}.json '${PROJECT_SOURCE_DIR}/assets/animations/${sample}.json'"
           WORKING_DIRECTORY ${cli_out})
  set_tests_properties(samples.${sample}_is_what_its_script_makes PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
endforeach()
# The motion capture sample is what keyframer-import makes of the shipped take, byte for byte (made in a copy of
# the assets' layout, so that it names its scene as the sample does).
add_test(NAME samples.mannequin_mocap_walk_is_what_the_import_makes
         COMMAND sh -c "rm -rf mocap_sample && mkdir -p mocap_sample/animations mocap_sample/characters && cp '${PROJECT_SOURCE_DIR}/assets/characters/mannequin.glb' mocap_sample/characters/ && '${kfi}' --scene mocap_sample/characters/mannequin.glb '${PROJECT_SOURCE_DIR}/assets/motion/cmu_walk.bvh' --map '${PROJECT_SOURCE_DIR}/assets/maps/cmu_to_mannequin.json' -o mocap_sample/animations/mannequin_mocap_walk.json 2>/dev/null && cmp mocap_sample/animations/mannequin_mocap_walk.json '${PROJECT_SOURCE_DIR}/assets/animations/mannequin_mocap_walk.json'"
         WORKING_DIRECTORY ${cli_out})
# The shipped take is what its script writes.
add_test(NAME samples.cmu_walk_bvh_is_what_its_script_makes
         COMMAND sh -c "python3 '${PROJECT_SOURCE_DIR}/tools/mocap/make_walk_bvh.py' regen_cmu_walk.bvh && cmp regen_cmu_walk.bvh '${PROJECT_SOURCE_DIR}/assets/motion/cmu_walk.bvh'"
         WORKING_DIRECTORY ${cli_out})
keyframer_cli_test(gltf_bad_extension 2 "the output must end in .glb or .gltf" -- ${kfg} ${wave} -o out.obj)
# A failure that is neither the input's nor the command line's (here a folder no file can be made in): one line,
# exit status 6.
keyframer_cli_test(render_unwritable_frames 6 "frame_00000.png" -- ${kfr} ${wave} --out /proc/self --frames 0:1 --size 8x8)
keyframer_cli_test(gltf_unwritable_output 6 "keyframer-gltf: .*x.glb" -- ${kfg} ${wave} -o /proc/self/x.glb)
# A write limit (ulimit -f) and a full filesystem: every writer says why in one line, keeps the old file, leaves no
# temporary; the editor goes on, the tools exit non-zero.
add_test(NAME cli.write_faults COMMAND ${cli}/write_faults_test.sh ${kf} ${kfr} ${kfg} ${wave} ${kfi} limit WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.write_faults PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
# Where no tmpfs can be mounted the full-disk half reports itself skipped (77), so a skip never counts as a pass.
add_test(NAME cli.write_faults_full_disk COMMAND ${cli}/write_faults_test.sh ${kf} ${kfr} ${kfg} ${wave} ${kfi} full WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.write_faults_full_disk PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120 SKIP_RETURN_CODE 77)
# keyframer-import and keyframer-diff: command lines, bad input (one line, nothing written), exit statuses.
keyframer_cli_test(import_no_output 2 "needs IN.gltf.IN.glb.IN.bvh.IN.fbx and -o OUT.json.OUT.txt" -- ${kfi} x.gltf)
# Motion capture in (BVH, FBX): the shipped walk's counts against its file, and every error in one line.
add_test(NAME cli.mocap_import COMMAND ${cli}/mocap_import_test.sh ${kfi} ${PROJECT_SOURCE_DIR})
# An FBX that Blender wrote, equal to the same action in glTF (tests/data/blender/make_mocap_rig.py).
add_test(NAME cli.fbx_import COMMAND ${cli}/fbx_import_test.sh ${kfi} ${kfd} ${PROJECT_SOURCE_DIR})
# What the import wrote opens in the editor and K, D and the dope sheet edit it.
add_test(NAME cli.mocap_edit COMMAND ${cli}/mocap_edit_test.sh ${kf} ${kfi} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.mocap_edit PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
keyframer_cli_test(import_gltf_output 2 "x.gltf: the output is a Keyframer animation" -- ${kfi} in.gltf -o x.gltf)
add_test(NAME cli.import_and_diff COMMAND ${cli}/import_diff_test.sh ${kfi} ${kfd} ${kfg} ${wave} WORKING_DIRECTORY ${cli_out})
# The verdicts themselves (exit statuses and counts), each of which a deliberately broken tool once got past:
# a translation-only difference, a manifest frame the render lacks, a file missing from the actual folder.
add_test(NAME cli.tool_verdicts COMMAND ${cli}/verdicts_test.sh ${kfd} ${kfr} $<TARGET_FILE:keyframer-compare> ${wave}
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.tool_verdicts PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
keyframer_cli_test(diff_usage 2 "needs two animation files" -- ${kfd} ${wave})
keyframer_cli_test(diff_missing_file 2 "keyframer-diff: nothing.json: cannot open" -- ${kfd} ${wave} nothing.json)
keyframer_cli_test(diff_equal 0 "within tolerance: 0 of 22 nodes" -- ${kfd} ${wave} ${PROJECT_SOURCE_DIR}/assets/animations/wave.txt)
keyframer_cli_test(diff_different 1 "robot1_upper_left_arm +59.99.* 651" -- ${kfd} ${wave} ${PROJECT_SOURCE_DIR}/assets/animations/wave_mirrored.json)
keyframer_cli_test(diff_keys_counts 1 "differ: A has 7 shown keyframes, B has" -- ${kfd} ${wave} ${PROJECT_SOURCE_DIR}/assets/animations/wave_mirrored.json --keys)
keyframer_cli_test(diff_json 1 "\"first_past\": 651" -- ${kfd} ${wave} ${PROJECT_SOURCE_DIR}/assets/animations/wave_mirrored.json --json)
keyframer_cli_test(gltf_too_few_keyframes 1 "playback needs at least 4 keyframes" -- ${kfg} ${cli}/three_frames.json -o x.glb)

# A lost device (faked through the test hook): one line, the keyframes saved beside the file, exit status 3.
# Any Vulkan failure mid-session, not only a lost device, saves the keyframes (headless, and in the window).
add_test(NAME cli.vulkan_error_saves_recovery COMMAND ${cli}/session_error_test.sh ${kf} headless
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.vulkan_error_saves_recovery PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
add_test(NAME window.vulkan_error_saves_recovery COMMAND ${cli}/session_error_test.sh ${kf} window
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(window.vulkan_error_saves_recovery PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 180)
keyframer_cli_test(device_lost_saves_recovery 3 "device was lost.*" --file ${cli_out}/lost.recovery.json --
  env KEYFRAMER_FAKE_DEVICE_LOST_AFTER=1 ${kf} --headless --script ${cli}/device_lost.kfs lost.json)
# A keyframe's mark dragged along the HUD timeline in the real window: the keyframe moves in time.
add_test(NAME window.timeline_drag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/timeline_drag_test.sh
         $<TARGET_FILE:keyframer> ${PROJECT_SOURCE_DIR} WORKING_DIRECTORY ${window_out})
set_tests_properties(window.timeline_drag PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
add_test(NAME window.curve_drag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/curve_drag_test.sh
         $<TARGET_FILE:keyframer> ${PROJECT_SOURCE_DIR} WORKING_DIRECTORY ${window_out})
set_tests_properties(window.curve_drag PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
# A key dragged in time in the dope sheet in the real window, the wheel scrolling the sheet, a click on a name.
add_test(NAME window.dope_sheet_drag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/dope_sheet_drag_test.sh
         $<TARGET_FILE:keyframer> ${PROJECT_SOURCE_DIR} WORKING_DIRECTORY ${window_out})
set_tests_properties(window.dope_sheet_drag PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
add_test(NAME window.ik_drag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/ik_drag_test.sh
         $<TARGET_FILE:keyframer> ${PROJECT_SOURCE_DIR} WORKING_DIRECTORY ${window_out})
set_tests_properties(window.ik_drag PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
add_test(NAME window.scene_drag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/scene_drag_test.sh
         $<TARGET_FILE:keyframer> $<TARGET_FILE:keyframer-imgdiff> ${PROJECT_SOURCE_DIR} WORKING_DIRECTORY ${window_out})
set_tests_properties(window.scene_drag PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 120)
add_test(NAME window.autosave COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/autosave_test.sh $<TARGET_FILE:keyframer>
         WORKING_DIRECTORY ${window_out})
set_tests_properties(window.autosave PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 180)
add_test(NAME window.capture_tools COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/capture_tools_test.sh
         $<TARGET_FILE:keyframer> $<TARGET_FILE:keyframer-imgdiff> WORKING_DIRECTORY ${window_out})
set_tests_properties(window.capture_tools PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}" TIMEOUT 300)
keyframer_cli_test(renderdoc_line_headless 0 "renderdoc-capture: RenderDoc captures presented frames" --
  ${kf} --headless --script ${cli}/renderdoc.kfs)

# --hud: a headless capture with the HUD against its golden. It shows the wave pose at keyframe 3, the arcball, and
# the panel: the status line wrapped between two of its fields ("... | stopped", then "S = 120 | linear | keyframe 3
# of 9") and the timeline with nine marks, the third highlighted, the whole strip inside the panel. The second
# capture, hud_range.png, shows a playback range; the third, hud_help.png (also docs/hud.png), the help panel as a
# grouped table over the range playing; the fourth, hud_curve.png (also docs/curve_panel.png), the curve panel with
# a dragged handle (tests/cli/hud.kfs says what to look for in each).
# The dope sheet: a headless --hud capture of the wave sample's keys, two of them dragged in time by script drags
# (tests/cli/dope_sheet.kfs says what it shows; also docs/dope_sheet.png).
add_test(NAME cli.dope_sheet_golden
         COMMAND sh -c "'$<TARGET_FILE:keyframer>' --headless --hud --validate --script '${cli}/dope_sheet.kfs' '${wave}' >/dev/null && '$<TARGET_FILE:keyframer-imgdiff>' '${PROJECT_SOURCE_DIR}/tests/golden/dope_sheet.png' dope_sheet.png dope_sheet.diff.png"
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.dope_sheet_golden PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
# IK posing: a headless --hud capture of robot1's right arm bent by dragging its end (tests/cli/ik.kfs says what it
# shows), picked through the real id pass.
add_test(NAME cli.ik_bent_golden
         COMMAND sh -c "'$<TARGET_FILE:keyframer>' --headless --hud --script '${cli}/ik.kfs' >/dev/null && '$<TARGET_FILE:keyframer-imgdiff>' '${PROJECT_SOURCE_DIR}/tests/golden/ik_bent.png' ik_bent.png ik_bent.diff.png"
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.ik_bent_golden PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
add_test(NAME cli.hud_capture_golden
         COMMAND sh -c "'$<TARGET_FILE:keyframer>' --headless --hud --script '${cli}/hud.kfs' '${wave}' >/dev/null && '$<TARGET_FILE:keyframer-imgdiff>' '${PROJECT_SOURCE_DIR}/tests/golden/hud_capture.png' hud_capture.png hud_capture.diff.png && '$<TARGET_FILE:keyframer-imgdiff>' '${PROJECT_SOURCE_DIR}/tests/golden/hud_range.png' hud_range.png hud_range.diff.png && '$<TARGET_FILE:keyframer-imgdiff>' '${PROJECT_SOURCE_DIR}/tests/golden/hud_help.png' hud_help.png hud_help.diff.png && '$<TARGET_FILE:keyframer-imgdiff>' '${PROJECT_SOURCE_DIR}/tests/golden/hud_curve.png' hud_curve.png hud_curve.diff.png"
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.hud_capture_golden PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")

# A scene of your own (docs/manual.md, "A scene of your own"). The mannequin is what its generator writes, byte for
# byte; a bad scene file is one line and exit status 1 in every program that takes --scene; a render of the
# mannequin names its eyes.
set(mannequin ${PROJECT_SOURCE_DIR}/assets/characters/mannequin.glb)
# The window benchmark's character of Cesium Man's size, generated (keyframer-mannequin --rig ... --textured).
add_test(NAME cli.generated_rig COMMAND ${cli}/generated_rig_test.sh $<TARGET_FILE:keyframer-mannequin> ${kf})
set_tests_properties(cli.generated_rig PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
keyframer_cli_test(mannequin_textured_alone 2 "--textured is for a generated rig" -- $<TARGET_FILE:keyframer-mannequin> m.glb --textured)
keyframer_cli_test(mannequin_rig_sides 2 "--rig 2: expected a side count from 3 to 64" -- $<TARGET_FILE:keyframer-mannequin> m.glb --rig 19 2 9)
add_test(NAME samples.mannequin_is_what_its_generator_makes
         COMMAND sh -c "'$<TARGET_FILE:keyframer-mannequin>' regen_mannequin.glb >/dev/null && cmp regen_mannequin.glb '${mannequin}'"
         WORKING_DIRECTORY ${cli_out})
# A scene of your own 100,000 nodes deep: no walk of the scene recurses (issue 36).
add_test(NAME cli.deep_chain_scene COMMAND ${cli}/deep_chain_test.sh $<TARGET_FILE:keyframer> $<TARGET_FILE:keyframer-gltf> $<TARGET_FILE:keyframer-render>)
set_tests_properties(cli.deep_chain_scene PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
# The mannequin's walk, made by its script in a folder laid out as assets/ is (so it names its scene alike).
add_test(NAME samples.mannequin_walk_is_what_its_script_makes
         COMMAND sh -c "mkdir -p walk/animations walk/characters && cp '${mannequin}' walk/characters/ && cd walk/animations && '$<TARGET_FILE:keyframer>' --headless --script '${PROJECT_SOURCE_DIR}/assets/animations/make_mannequin_walk.kfs' --scene ../characters/mannequin.glb mannequin_walk.json >/dev/null && cmp mannequin_walk.json '${PROJECT_SOURCE_DIR}/assets/animations/mannequin_walk.json'"
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(samples.mannequin_walk_is_what_its_script_makes PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
# The walk keyed again with overlapping action (arms' keys 10 steps late, the head keyed alone): its script on a
# copy of the walk, beside it.
add_test(NAME samples.mannequin_overlap_is_what_its_script_makes
         COMMAND sh -c "mkdir -p overlap/animations overlap/characters && cp '${mannequin}' overlap/characters/ && cp '${PROJECT_SOURCE_DIR}/assets/animations/mannequin_walk.json' overlap/animations/mannequin_overlap.json && cd overlap/animations && '$<TARGET_FILE:keyframer>' --headless --script '${PROJECT_SOURCE_DIR}/assets/animations/make_mannequin_overlap.kfs' mannequin_overlap.json >/dev/null && cmp mannequin_overlap.json '${PROJECT_SOURCE_DIR}/assets/animations/mannequin_overlap.json'"
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(samples.mannequin_overlap_is_what_its_script_makes PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
# keyframer-render of a scene of your own (the file names it) through the front camera, with a manifest that names
# the scene, verified by rendering again.
add_test(NAME cli.render_scene_manifest
         COMMAND sh -c "rm -rf scene_frames && '${kfr}' '${PROJECT_SOURCE_DIR}/assets/animations/mannequin_walk.json' --out scene_frames --view front_camera --frames 0:3 --size 64x64 --manifest scene_frames/m.json && grep -q '\"scene\":' scene_frames/m.json && '${kfr}' --verify scene_frames/m.json | grep -q 'verified 3 frames of 1 manifests on .*: 0 mismatches'"
         WORKING_DIRECTORY ${cli_out})
set_tests_properties(cli.render_scene_manifest PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV}")
keyframer_cli_test(scene_missing 1 "keyframer: no/such.glb: cannot open" -- ${kf} --headless --script ${cli}/capture.kfs --scene no/such.glb)
keyframer_cli_test(scene_not_gltf 1 "bad_file.json: not a readable glTF file" -- ${kfr} ${wave} --out r --scene ${cli}/bad_file.json)
keyframer_cli_test(scene_bad_view 2 "--view robot1: expected sky or front_camera" -- ${kfr} ${wave} --out r --scene ${mannequin} --view robot1)
keyframer_cli_test(scene_needs_its_nodes 1 "wave.json: at nodes: expected 21 nodes, found 22" -- ${kfr} ${wave} --out r --scene ${mannequin})

# The mannequin, and a skinned glTF that another program wrote (three.js's GLTFExporter: tests/data/threejs_skinned.glb,
# made by tools/gltf/three_export_skinned.mjs), opened, posed, keyed, exported and played by three.js.
add_test(NAME gltf.threejs_scene COMMAND ${cli}/threejs_scene_test.sh $<TARGET_FILE:keyframer> ${kfg} ${kfi} ${kfd} ${PROJECT_SOURCE_DIR}
         ${mannequin} ${cli}/mannequin_poses.kfs)
add_test(NAME gltf.threejs_exporter_skin COMMAND ${cli}/threejs_scene_test.sh $<TARGET_FILE:keyframer> ${kfg} ${kfi} ${kfd} ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_SOURCE_DIR}/data/threejs_skinned.glb ${cli}/threejs_tube_poses.kfs)
# A Z-up character's root matrix (Cesium Man's layout) kept on import: its own animation stands as three.js plays it.
add_test(NAME gltf.zup_root COMMAND ${cli}/zup_root_test.sh $<TARGET_FILE:keyframer> ${kfi} ${PROJECT_SOURCE_DIR})
set_tests_properties(gltf.zup_root PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV};KEYFRAMER_NPM=${PROJECT_SOURCE_DIR}/build/npm")
set_tests_properties(gltf.threejs_scene gltf.threejs_exporter_skin PROPERTIES ENVIRONMENT "${KEYFRAMER_LAVAPIPE_ENV};KEYFRAMER_NPM=${PROJECT_SOURCE_DIR}/build/npm"
                     SKIP_RETURN_CODE 77)

# Style: every C++ source is formatted as .clang-format says (tools/format.sh changes them so).
add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
