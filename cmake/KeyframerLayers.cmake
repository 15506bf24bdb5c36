# The layers of Keyframer's source tree, as the build enforces them (docs/architecture.md, "Layers").
#
# keyframer_layer(NAME FOLDER folder [NO_VULKAN] [LAYERS layer...] [PUBLIC lib...] [PRIVATE lib...] SOURCES ...)
# makes the static library keyframer_NAME of one folder, linked PUBLIC to the layers it may use. Before the
# library compiles, tools/check_layers.cmake reads every #include "engine/..." and "editor/..." of the folder's
# files: one that names a folder outside the layer and those it may use (directly or through them) fails the
# build with a line naming the file, the line and the rule. NO_VULKAN puts a <vulkan/vulkan.h> that stops the
# compiler first on the library's include path, so a Vulkan header included there even through another header
# fails too.

set(KEYFRAMER_NO_VULKAN_DIR ${PROJECT_BINARY_DIR}/no-vulkan)
foreach(header vulkan.h vulkan_core.h)
  file(WRITE ${KEYFRAMER_NO_VULKAN_DIR}/vulkan/${header}
       "#error \"this layer sees no Vulkan (NO_VULKAN in its CMakeLists.txt; docs/architecture.md, Layers)\"\n")
endforeach()

function(keyframer_layer name)
  cmake_parse_arguments(L "NO_VULKAN" "FOLDER" "LAYERS;PUBLIC;PRIVATE;SOURCES" ${ARGN})
  set(target keyframer_${name})
  add_library(${target} STATIC ${L_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  set(links)
  set(allowed ${L_FOLDER})
  foreach(layer ${L_LAYERS})
    if(NOT TARGET keyframer_${layer})
      message(FATAL_ERROR "layer ${name} uses ${layer}, which is not defined before it")
    endif()
    list(APPEND links keyframer_${layer})
    get_property(below GLOBAL PROPERTY KEYFRAMER_LAYER_FOLDERS_${layer})
    list(APPEND allowed ${below})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL PROPERTY KEYFRAMER_LAYER_FOLDERS_${name} ${allowed})
  target_link_libraries(${target} PUBLIC ${links} ${L_PUBLIC} PRIVATE ${L_PRIVATE} keyframer_warnings)
  if(L_NO_VULKAN)
    target_include_directories(${target} BEFORE PRIVATE ${KEYFRAMER_NO_VULKAN_DIR})
  endif()

  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${L_FOLDER}/*.h ${PROJECT_SOURCE_DIR}/${L_FOLDER}/*.cpp)
  string(REPLACE ";" "," allowed_list "${allowed}")
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${name}.layer-checked)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DFOLDER=${L_FOLDER} -DALLOWED=${allowed_list} -DROOT=${PROJECT_SOURCE_DIR}
            -DSTAMP=${stamp} -P ${PROJECT_SOURCE_DIR}/tools/check_layers.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/tools/check_layers.cmake
    COMMENT "Checking the includes of ${L_FOLDER}/" VERBATIM)
  add_custom_target(${target}_layer DEPENDS ${stamp})
  add_dependencies(${target} ${target}_layer)
endfunction()

# keyframer_program(NAME SOURCES file... LIBS lib...): one of Keyframer's programs, with the warnings, written
# into the top of the build folder beside the others (where the tests and the scripts find them).
function(keyframer_program name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${P_SOURCES})
  target_link_libraries(${name} PRIVATE ${P_LIBS} keyframer_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

# keyframer_library(NAME SOURCES file... PUBLIC lib... PRIVATE lib...): a static library of a program's core,
# which the tests link too.
function(keyframer_library name)
  cmake_parse_arguments(P "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${P_SOURCES})
  target_link_libraries(${name} PUBLIC ${P_PUBLIC} PRIVATE ${P_PRIVATE} keyframer_warnings)
endfunction()
