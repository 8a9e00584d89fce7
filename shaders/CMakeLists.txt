# GLSL compiled to SPIR-V by glslc at build time; the .spv files live only in the build tree.
find_program(GLSLC glslc REQUIRED)
set(CALVARIA_SHADER_SOURCES mesh.vert mesh.frag)
set(spirv_files)
foreach(source IN LISTS CALVARIA_SHADER_SOURCES)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/${source}.spv")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND "${GLSLC}" --target-env=vulkan1.3 -Werror -O -o "${output}" "${CMAKE_CURRENT_SOURCE_DIR}/${source}"
    DEPENDS "${source}"
    COMMENT "glslc ${source}"
    VERBATIM)
  list(APPEND spirv_files "${output}")
endforeach()
add_custom_target(calvaria_shaders ALL DEPENDS ${spirv_files})
set(CALVARIA_SHADER_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL "where the compiled shaders are")
