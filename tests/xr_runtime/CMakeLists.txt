find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)

# The simulated headset: an OpenXR runtime that the Khronos loader loads through XR_RUNTIME_JSON,
# for the VR tests and for trying `calvaria vr` without hardware (see the README).
add_library(calvaria_simulated_xr MODULE
  instance.cpp
  session.cpp
  spaces.cpp
  swapchain.cpp
  actions.cpp
  interaction_profiles.cpp
  hand_tracking.cpp
  input_script.cpp
)
# Vulkan and OpenXR structs are set up as {TYPE} with the rest zeroed, as both APIs intend.
target_compile_options(calvaria_simulated_xr PRIVATE -Wno-missing-field-initializers)
set_target_properties(calvaria_simulated_xr PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Only xrNegotiateLoaderRuntimeInterface is exported; the rest the loader reaches through it.
target_link_options(calvaria_simulated_xr PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map" "LINKER:--no-undefined")
target_link_libraries(calvaria_simulated_xr PRIVATE OpenXR::headers Vulkan::Vulkan glm::glm PkgConfig::stb nlohmann_json::nlohmann_json
                      calvaria_options)

# The manifest, with the library's absolute path in the build tree.
set(CALVARIA_SIMULATED_XR_MANIFEST "${CMAKE_CURRENT_BINARY_DIR}/calvaria_simulated_xr.json" CACHE INTERNAL "")
file(GENERATE OUTPUT "${CALVARIA_SIMULATED_XR_MANIFEST}" CONTENT "{
  \"file_format_version\": \"1.0.0\",
  \"runtime\": {
    \"name\": \"Calvaria simulated headset\",
    \"library_path\": \"$<TARGET_FILE:calvaria_simulated_xr>\"
  }
}
")
