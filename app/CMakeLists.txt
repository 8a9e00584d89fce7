# The calvaria executable: command-line wiring over the layers below. No geometry here.
add_executable(calvaria
  main.cpp
  asset_location.cpp
  mesh_summary.cpp
  info_command.cpp
  convert_command.cpp
  mesh_from_volume_command.cpp
  defect_command.cpp
  cut_command.cpp
  implant_command.cpp
  run_command.cpp
  render_command.cpp
  picture.cpp
  picture_inputs.cpp
  view_command.cpp
  viewer_panel.cpp
  editing_controls.cpp
  planning_panel.cpp
  product_maker.cpp
  view_script.cpp
  vr_command.cpp
  vr_controls.cpp
  vr_spectator.cpp
)
target_compile_definitions(calvaria PRIVATE CALVARIA_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(calvaria PRIVATE calvaria::planning calvaria::interaction calvaria::renderer calvaria::xr
                      CLI11::CLI11 spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json glfw calvaria_options)
install(TARGETS calvaria RUNTIME DESTINATION bin)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/assets/" DESTINATION share/calvaria/assets)
