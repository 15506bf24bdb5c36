# Checks that the files of one folder include only the folders its layer may use (cmake/KeyframerLayers.cmake).
#   cmake -DFOLDER=engine/runtime -DALLOWED=engine/runtime,engine/math -DROOT=<source dir> [-DSTAMP=file]
#         -P tools/check_layers.cmake
# Every #include "engine/X/..." or "editor/..." is compared with ALLOWED (folders, each allowing itself and no
# subfolder); each one outside them is a line "FILE:LINE: includes HEADER, but FOLDER/ may use only ...", and the
# check fails.
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED FOLDER OR NOT DEFINED ALLOWED OR NOT DEFINED ROOT)
  message(FATAL_ERROR "usage: cmake -DFOLDER=... -DALLOWED=a,b -DROOT=... -P check_layers.cmake")
endif()
string(REPLACE "," ";" allowed "${ALLOWED}")
file(GLOB files ${ROOT}/${FOLDER}/*.h ${ROOT}/${FOLDER}/*.cpp)
list(SORT files)
set(failures)
foreach(file ${files})
  file(STRINGS ${file} lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]+\"((engine|editor)/[^\"]*)\"")
      set(header ${CMAKE_MATCH_1})
      get_filename_component(header_folder ${header} DIRECTORY)
      if(NOT header_folder IN_LIST allowed)
        file(RELATIVE_PATH relative ${ROOT} ${file})
        string(REPLACE ";" ", " said "${allowed}")
        list(APPEND failures "${relative}:${number}: includes ${header}, but ${FOLDER}/ may use only ${said}")
      endif()
    endif()
  endforeach()
endforeach()
if(failures)
  foreach(failure IN LISTS failures)
    message(NOTICE "${failure}")  # one line each, never wrapped
  endforeach()
  message(FATAL_ERROR "${FOLDER}/ breaks its layer (docs/architecture.md, Layers)")
endif()
if(DEFINED STAMP)
  file(WRITE ${STAMP} "")
endif()
