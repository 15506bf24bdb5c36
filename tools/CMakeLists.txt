add_executable(keyframer-imgdiff imgdiff.cpp)
target_link_libraries(keyframer-imgdiff PRIVATE keyframer_engine keyframer_warnings)
set_target_properties(keyframer-imgdiff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-render: batch rendering of playback steps.
find_package(OpenSSL REQUIRED)
add_library(keyframer_batch STATIC render/batch.cpp render/contact_sheet.cpp render/manifest.cpp)
target_link_libraries(keyframer_batch PUBLIC keyframer_engine
                      PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json keyframer_warnings)
find_package(Threads REQUIRED)
target_link_libraries(keyframer_batch PUBLIC Threads::Threads)
add_executable(keyframer-render render/main.cpp)
target_link_libraries(keyframer-render PRIVATE keyframer_batch keyframer_warnings)
target_include_directories(keyframer-render PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(keyframer-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-gltf: glTF 2.0 export.
add_library(keyframer_gltf STATIC gltf/gltf_export.cpp gltf/scene_export.cpp)
target_link_libraries(keyframer_gltf PUBLIC keyframer_engine PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF keyframer_warnings)
add_executable(keyframer-gltf gltf/main.cpp)
target_link_libraries(keyframer-gltf PRIVATE keyframer_gltf keyframer_warnings)
set_target_properties(keyframer-gltf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-bench: the benchmark suite (Google Benchmark), built by default.
find_package(benchmark REQUIRED)
add_executable(keyframer-bench bench/bench.cpp)
target_link_libraries(keyframer-bench PRIVATE keyframer_editor keyframer_batch keyframer_characters benchmark::benchmark keyframer_warnings)
set_target_properties(keyframer-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-soak: long headless playback, resident memory at the start and the end.
add_executable(keyframer-soak soak/soak.cpp)
target_link_libraries(keyframer-soak PRIVATE keyframer_editor keyframer_warnings)
set_target_properties(keyframer-soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-compare: folders of PNGs compared pairwise, with an HTML report (the golden tests write one too).
add_library(keyframer_compare STATIC compare/compare_report.cpp)
target_link_libraries(keyframer_compare PUBLIC keyframer_engine PRIVATE OpenSSL::Crypto keyframer_warnings)
add_executable(keyframer-compare compare/main.cpp)
target_link_libraries(keyframer-compare PRIVATE keyframer_compare keyframer_warnings)
set_target_properties(keyframer-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-import: a glTF animation in (the reader is the engine's, engine/anim/gltf_import.cpp).
add_executable(keyframer-import gltf/import_main.cpp)
target_link_libraries(keyframer-import PRIVATE keyframer_engine keyframer_warnings)
set_target_properties(keyframer-import PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-diff: two animations compared pose by pose.
add_library(keyframer_diff STATIC diff/anim_diff.cpp)
target_link_libraries(keyframer_diff PUBLIC keyframer_engine PRIVATE nlohmann_json::nlohmann_json keyframer_warnings)
add_executable(keyframer-diff diff/main.cpp)
target_link_libraries(keyframer-diff PRIVATE keyframer_diff keyframer_warnings)
set_target_properties(keyframer-diff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# keyframer-mannequin: writes assets/characters/mannequin.glb, the character Keyframer ships.
add_library(keyframer_characters STATIC characters/characters.cpp)
target_link_libraries(keyframer_characters PUBLIC keyframer_gltf PRIVATE nlohmann_json::nlohmann_json keyframer_warnings)
target_include_directories(keyframer_characters PUBLIC ${PROJECT_SOURCE_DIR})
add_executable(keyframer-mannequin characters/make_mannequin.cpp)
target_link_libraries(keyframer-mannequin PRIVATE keyframer_characters keyframer_warnings)
target_include_directories(keyframer-mannequin PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(keyframer-mannequin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
