# libFuzzer targets (cmake --preset fuzz; tools/fuzz.sh runs each for a while on the seed corpora).
foreach(target fuzz_json fuzz_classic fuzz_script)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_json PRIVATE keyframer_engine)
target_link_libraries(fuzz_classic PRIVATE keyframer_engine)
target_link_libraries(fuzz_script PRIVATE keyframer_editor)
