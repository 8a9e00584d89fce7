# The interaction layer (see DESIGN.md): the Scene the renderer draws, the camera, and (with their
# issue) the tools. No Vulkan, GLFW or OpenXR here.
find_package(glm REQUIRED)
add_library(interaction
  src/hand_grab.cpp
  src/plan_scene.cpp
  src/render_interop.cpp
  src/slice_scene.cpp
  src/plan_history.cpp
  src/pointer_ray.cpp
  src/tool.cpp
  src/gizmo_handle.cpp
  src/select_tool.cpp
  src/cutting_plane_tool.cpp
  src/adjust_plane_tool.cpp
  src/cut_path_tool.cpp
  src/template_tool.cpp
  src/marker_tool.cpp
  src/screw_tool.cpp
  src/measure_tool.cpp
  src/move_segment_tool.cpp
  src/implant_preview.cpp
  src/plate_preview.cpp
  src/plate_parameters.cpp
  src/deviation_scene.cpp
  src/segment_drag.cpp
  src/editing_session.cpp
)
add_library(calvaria::interaction ALIAS interaction)
target_include_directories(interaction PUBLIC include)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(interaction PUBLIC calvaria::planning calvaria::scene Threads::Threads PRIVATE fmt::fmt calvaria_options)
