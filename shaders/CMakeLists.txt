# GLSL compiled to SPIR-V by glslc at build time, as C array text (`glslc -mfmt=num`) that the renderer
# compiles in: no shader files to find at run time, and no .spv in the source tree.
find_program(GLSLC glslc REQUIRED)
file(GLOB CALVARIA_SHADER_INCLUDES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl")
set(spirv_files)
# calvaria_shader(SOURCE OUTPUT_NAME [DEFINES...]): one compiled variant of a shader.
function(calvaria_shader source name)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/${name}.spv.inc")
  set(defines)
  foreach(define IN LISTS ARGN)
    list(APPEND defines "-D${define}")
  endforeach()
  get_filename_component(stage "${source}" LAST_EXT)
  string(SUBSTRING "${stage}" 1 -1 stage)
  add_custom_command(
    OUTPUT "${output}"
    COMMAND "${GLSLC}" --target-env=vulkan1.3 -Werror -O -fshader-stage=${stage} ${defines} -mfmt=num -o "${output}"
            "${CMAKE_CURRENT_SOURCE_DIR}/${source}"
    DEPENDS "${source}" ${CALVARIA_SHADER_INCLUDES}
    COMMENT "glslc ${name}"
    VERBATIM)
  set(spirv_files ${spirv_files} "${output}" PARENT_SCOPE)
endfunction()

calvaria_shader(mesh.vert mesh.vert)
calvaria_shader(marker.vert marker.vert)
calvaria_shader(line.vert line.vert)
calvaria_shader(screen.vert screen.vert)
calvaria_shader(world.vert world.vert)
calvaria_shader(lit.frag lit.frag)
calvaria_shader(lit.frag lit_section.frag SECTION_VIEW)
calvaria_shader(lit.frag lit_marker.frag MARKER)
calvaria_shader(lit.frag lit_marker_section.frag MARKER SECTION_VIEW)
calvaria_shader(flat.frag flat.frag)
calvaria_shader(imgui.vert imgui.vert)
calvaria_shader(imgui_world.vert imgui_world.vert)
calvaria_shader(imgui.frag imgui.frag)
calvaria_shader(slice.vert slice.vert)
calvaria_shader(slice.vert slice_screen.vert ON_SCREEN)
calvaria_shader(slice.frag slice.frag)

add_custom_target(calvaria_shaders ALL DEPENDS ${spirv_files})
set(CALVARIA_SHADER_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL "where the compiled shaders are")
set(CALVARIA_SHADER_OUTPUTS "${spirv_files}" CACHE INTERNAL "the compiled shaders, as C array text")
