# GLSL 4.50 sources compiled to SPIR-V at build time and embedded as C arrays (nothing generated is committed).
set(KEYFRAMER_SHADERS mesh.vert diffuse.frag solid.frag pick.frag skinned.vert mesh_diffuse.frag mesh_solid.frag
    mesh_pick.frag panel.vert panel.frag)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders)
file(MAKE_DIRECTORY ${generated_dir})
set(headers)
foreach(shader ${KEYFRAMER_SHADERS})
  string(REPLACE "." "_" var ${shader})
  set(out ${generated_dir}/${var}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.0 --vn kSpirv_${var} -o ${out}
            ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    COMMENT "glslangValidator ${shader}"
    VERBATIM)
  list(APPEND headers ${out})
endforeach()
add_custom_target(keyframer_shaders DEPENDS ${headers})
add_library(keyframer_shader_headers INTERFACE)
target_include_directories(keyframer_shader_headers INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(keyframer_shader_headers keyframer_shaders)
