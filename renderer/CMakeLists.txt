# The renderer layer (see DESIGN.md): Vulkan 1.3 passes and targets that draw a plain-data Scene.
find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 3.3 REQUIRED)
add_library(renderer
  src/desktop_window.cpp
  src/gpu_context.cpp
  src/gpu_resources.cpp
  src/headset_target.cpp
  src/imgui_pass.cpp
  src/mesh_pass.cpp
  src/offscreen_renderer.cpp
  src/overlay_geometry.cpp
  src/overlay_pass.cpp
  src/slice_pass.cpp
  src/pass_layout.cpp
  src/pipeline_builder.cpp
  src/rgba_image.cpp
  src/scene_images.cpp
  src/scene_renderer.cpp
  src/scene_uniforms.cpp
  src/shader_code.cpp
  src/vulkan_handle.cpp
  src/window_target.cpp
)
add_library(calvaria::renderer ALIAS renderer)
target_include_directories(renderer PUBLIC include PRIVATE src "${CALVARIA_SHADER_DIR}")
target_link_libraries(renderer PUBLIC calvaria::scene Vulkan::Vulkan PkgConfig::imgui PRIVATE PkgConfig::stb glfw calvaria_options)
add_dependencies(renderer calvaria_shaders)
set_source_files_properties(src/shader_code.cpp PROPERTIES OBJECT_DEPENDS "${CALVARIA_SHADER_OUTPUTS}")
# Vulkan structs are begun as `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`, the rest zero: that idiom
# is what this warning flags.
target_compile_options(renderer PRIVATE -Wno-missing-field-initializers)
