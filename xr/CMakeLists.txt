# The xr layer (see DESIGN.md): OpenXR instance and session, the frame loop into the renderer's
# multiview pass, controllers turned into the tools' pointer events.
add_library(xr STATIC
  src/controller_actions.cpp
  src/hand_tracking.cpp
  src/headset.cpp
  src/world_placement.cpp
  src/xr_error.cpp
)
add_library(calvaria::xr ALIAS xr)
target_include_directories(xr PUBLIC include)
target_compile_options(xr PRIVATE -Wno-missing-field-initializers)
target_link_libraries(xr PUBLIC calvaria::renderer calvaria::interaction OpenXR::openxr_loader OpenXR::headers PRIVATE nlohmann_json::nlohmann_json calvaria_options)
