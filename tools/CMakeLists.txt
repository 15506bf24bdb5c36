# The other programs. Each core is a library the tests link too; keyframer_program and keyframer_library are in
# cmake/KeyframerLayers.cmake. keyframer-bench and keyframer-soak drive the Editor through editor/editor.h, as a
# person or a script does (docs/architecture.md, "Layers").
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)

keyframer_program(keyframer-imgdiff SOURCES imgdiff.cpp LIBS keyframer_engine)

# keyframer-render: batch rendering of playback steps.
keyframer_library(keyframer_batch SOURCES render/batch.cpp render/contact_sheet.cpp render/manifest.cpp
  PUBLIC keyframer_engine Threads::Threads PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json)
keyframer_program(keyframer-render SOURCES render/main.cpp LIBS keyframer_batch)

# keyframer-gltf: glTF 2.0 export.
keyframer_library(keyframer_gltf SOURCES gltf/gltf_export.cpp gltf/scene_export.cpp
  PUBLIC keyframer_engine PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
keyframer_program(keyframer-gltf SOURCES gltf/main.cpp LIBS keyframer_gltf)

# keyframer-bench: the benchmark suite (Google Benchmark), built by default.
keyframer_program(keyframer-bench SOURCES bench/bench.cpp
  LIBS keyframer_editor keyframer_batch keyframer_characters keyframer_mocap benchmark::benchmark)

# keyframer-soak: long headless playback, resident memory at the start and the end.
keyframer_program(keyframer-soak SOURCES soak/soak.cpp LIBS keyframer_editor)

# keyframer-compare: folders of PNGs compared pairwise, with an HTML report (the golden tests write one too).
keyframer_library(keyframer_compare SOURCES compare/compare_report.cpp PUBLIC keyframer_engine PRIVATE OpenSSL::Crypto)
keyframer_program(keyframer-compare SOURCES compare/main.cpp LIBS keyframer_compare)

# keyframer-import: a glTF animation in (the reader is the engine's, engine/anim/gltf_import.cpp).
keyframer_program(keyframer-import SOURCES gltf/import_main.cpp LIBS keyframer_engine keyframer_mocap)

# keyframer-diff: two animations compared pose by pose.
keyframer_library(keyframer_diff SOURCES diff/anim_diff.cpp PUBLIC keyframer_engine PRIVATE nlohmann_json::nlohmann_json)
keyframer_program(keyframer-diff SOURCES diff/main.cpp LIBS keyframer_diff)

# keyframer-mannequin: writes assets/characters/mannequin.glb, the character Keyframer ships.
keyframer_library(keyframer_characters SOURCES characters/characters.cpp
  PUBLIC keyframer_gltf PRIVATE nlohmann_json::nlohmann_json)
keyframer_program(keyframer-mannequin SOURCES characters/make_mannequin.cpp LIBS keyframer_characters)
