# The calvaria executable: command-line wiring over the layers below. No geometry here.
# cli/ the subcommands, editing/ the plan's tools as the desktop and the headset both drive them,
# desktop/ the viewer's window and panels, vr/ the headset's session, hands and spectator.
add_executable(calvaria
  main.cpp
  cli/asset_location.cpp
  cli/mesh_summary.cpp
  cli/info_command.cpp
  cli/convert_command.cpp
  cli/convert_volume_command.cpp
  cli/mesh_from_volume_command.cpp
  cli/outer_surface_command.cpp
  cli/new_command.cpp
  cli/defect_command.cpp
  cli/cut_command.cpp
  cli/implant_command.cpp
  cli/plate_command.cpp
  cli/die_command.cpp
  cli/compare_command.cpp
  cli/compared_shape.cpp
  cli/deviation_views.cpp
  cli/postop_command.cpp
  cli/run_command.cpp
  cli/render_command.cpp
  cli/picture.cpp
  cli/picture_inputs.cpp
  cli/slice_picture.cpp
  cli/view_command.cpp
  cli/vr_command.cpp
  editing/editing_controls.cpp
  editing/ct_slices.cpp
  desktop/desktop_viewer.cpp
  desktop/viewer_panel.cpp
  desktop/slice_views.cpp
  desktop/file_browser.cpp
  desktop/opened_files.cpp
  desktop/planning_panel.cpp
  desktop/product_maker.cpp
  desktop/view_script.cpp
  vr/vr_session.cpp
  vr/vr_controls.cpp
  vr/vr_spectator.cpp
)
target_include_directories(calvaria PRIVATE cli editing desktop vr)
target_compile_definitions(calvaria PRIVATE CALVARIA_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(calvaria PRIVATE calvaria::planning calvaria::interaction calvaria::renderer calvaria::xr
                      CLI11::CLI11 spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json glfw calvaria_options)
install(TARGETS calvaria RUNTIME DESTINATION bin)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/assets/" DESTINATION share/calvaria/assets)
