add_executable(keyframer_unit_tests
  unit/math_test.cpp
  unit/arcball_test.cpp
  unit/scene_test.cpp
  unit/keyframe_list_test.cpp
  unit/playback_test.cpp
  unit/animation_file_test.cpp
)
target_link_libraries(keyframer_unit_tests PRIVATE keyframer_engine GTest::gtest_main keyframer_warnings)
target_compile_definitions(keyframer_unit_tests PRIVATE KEYFRAMER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(keyframer_unit_tests DISCOVERY_MODE PRE_TEST)
