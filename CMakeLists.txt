cmake_minimum_required(VERSION 3.25)
project(Keyframer VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KEYFRAMER_WERROR "Treat warnings as errors (on in CI)" OFF)
option(KEYFRAMER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KEYFRAMER_FUZZ "Build the libFuzzer targets (needs clang; implies ASan and UBSan)" OFF)

if(KEYFRAMER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KEYFRAMER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KEYFRAMER_FUZZ needs clang (cmake --preset fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(keyframer_warnings INTERFACE)
target_compile_options(keyframer_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused
  -Woverloaded-virtual -Wconversion -Wsign-conversion -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough
  -Wno-missing-field-initializers)  # Vulkan structs are zero-filled by {sType} on purpose
if(KEYFRAMER_WERROR)
  target_compile_options(keyframer_warnings INTERFACE -Werror)
endif()

find_package(glm REQUIRED)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(nlohmann_json REQUIRED)
find_package(simdjson REQUIRED)  # Debian's libsimdjson-dev: the JSON animation reader (engine/anim/animation_json.cpp)
find_package(JPEG REQUIRED)  # Debian's libjpeg-dev (libjpeg-turbo): a scene's JPEG textures (engine/image/decode.cpp)
find_package(TinyGLTF REQUIRED)  # Debian's libtinygltf-dev: the glTF reader (engine/anim/gltf_import.cpp)
find_package(PNG REQUIRED)
# Debian's libassimp-dev: FBX motion capture in (engine/mocap/fbx.cpp). Linked as the library alone, not through
# its CMake target: that target also links libdraco, which carries a copy of tinygltf of another version and
# exports its symbols, so a program that lists libdraco before libtinygltf would run draco's tinygltf on our
# glTF files (it crashes freeing a Model). Loaded as assimp's own dependency, draco comes after libtinygltf.
find_library(KEYFRAMER_ASSIMP_LIBRARY NAMES assimp REQUIRED)
find_path(KEYFRAMER_ASSIMP_INCLUDE assimp/Importer.hpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
find_package(GTest REQUIRED)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(KeyframerLayers)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(editor)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(KEYFRAMER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
