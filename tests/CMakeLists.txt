# Tests mirror the source tree: planning/ROOM/src/X.cpp is tested by tests/planning/ROOM/X_test.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(calvaria_test_support STATIC support/synthetic_meshes.cpp support/varied_defects.cpp
            support/dicom_series_writer.cpp)
target_include_directories(calvaria_test_support PUBLIC support)
target_link_libraries(calvaria_test_support PUBLIC calvaria::planning PRIVATE gdcmMSFF calvaria_options)

set(CALVARIA_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(CALVARIA_ASSETS "${PROJECT_SOURCE_DIR}/assets")

add_subdirectory(xr_runtime)

add_executable(planning_tests
  planning/compare/grid_thinning_test.cpp
  planning/compare/landmark_alignment_test.cpp
  planning/compare/surface_comparison_test.cpp
  planning/ct/outer_bone_surface_test.cpp
  planning/ct/slice_contours_test.cpp
  planning/cutting/cut_path_test.cpp
  planning/cutting/plane_cut_test.cpp
  planning/cutting/plane_section_test.cpp
  planning/geometry/plane_fit_test.cpp
  planning/geometry/thin_plate_spline_test.cpp
  planning/geometry/grown_polygon_test.cpp
  planning/implant/defect_test.cpp
  planning/implant/implant_design_test.cpp
  planning/implant/reference_surface_test.cpp
  planning/implant/symmetry_plane_test.cpp
  planning/implant/varied_defect_test.cpp
  planning/io/bad_input_test.cpp
  planning/io/dicom_series_test.cpp
  planning/io/mesh_io_test.cpp
  planning/io/volume_io_test.cpp
  planning/mesh/mesh_boolean_test.cpp
  planning/mesh/mesh_repair_test.cpp
  planning/mesh/mesh_simplify_test.cpp
  planning/mesh/mesh_topology_test.cpp
  planning/mesh/short_edge_collapse_test.cpp
  planning/mesh/tri_mesh_test.cpp
  planning/plan/implant_plan_test.cpp
  planning/plate/cranioplasty_plate_test.cpp
  planning/plate/hydroforming_die_test.cpp
  planning/plate/plate_drawing_test.cpp
  planning/plan/plan_evaluation_test.cpp
  planning/plan/postop_matching_test.cpp
  planning/plan/plan_run_test.cpp
  planning/plan/plan_test.cpp
  planning/plan/template_plan_test.cpp
  planning/spatial/scene_index_test.cpp
  planning/strip_template/outer_surface_test.cpp
  planning/strip_template/strip_template_test.cpp
  planning/strip_template/template_printout_test.cpp
  planning/volume/mesh_from_volume_test.cpp
  planning/volume/volume_slice_test.cpp
)
target_compile_definitions(planning_tests PRIVATE CALVARIA_TEST_DATA="${CALVARIA_TEST_DATA}"
                           CALVARIA_ASSETS="${CALVARIA_ASSETS}" CALVARIA_VTK_MESHER="${PROJECT_SOURCE_DIR}/bench/vtk_mesh_mask.py")
target_link_libraries(planning_tests PRIVATE calvaria_test_support calvaria::planning GTest::gtest_main
                      nlohmann_json::nlohmann_json ZLIB::ZLIB Nifti::nifti2 calvaria_options)
gtest_discover_tests(planning_tests PROPERTIES LABELS planning DISCOVERY_TIMEOUT 60)

# DICOM series for the command-line tests, written with GDCM from the bundled CT.
add_executable(write_dicom_series tools/write_dicom_series.cpp)
target_link_libraries(write_dicom_series PRIVATE calvaria_test_support calvaria::planning calvaria_options)

# The command line as a user meets it: exit codes, one-line errors, the bundled data.
add_test(NAME cli COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh" "$<TARGET_FILE:calvaria>"
         "${CALVARIA_TEST_DATA}" "${CALVARIA_ASSETS}" "$<TARGET_FILE:write_dicom_series>")
set_tests_properties(cli PROPERTIES LABELS cli TIMEOUT 900)

# `calvaria compare` against Open3D (Debian's python3-open3d): the same pairs, transforms and mean deviations.
add_test(NAME compare_open3d COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/compare/open3d_check.py" "$<TARGET_FILE:calvaria>"
         "${CALVARIA_ASSETS}" "${CMAKE_CURRENT_BINARY_DIR}/compare_open3d")
set_tests_properties(compare_open3d PROPERTIES LABELS cli TIMEOUT 300)

# The renderer on Mesa's lavapipe with the validation layer on; golden images in render/expected/.
add_executable(render_tests
  render/golden_image.cpp
  render/offscreen_renderer_test.cpp
  render/overlay_geometry_test.cpp
)
target_compile_definitions(render_tests PRIVATE
                           CALVARIA_RENDER_EXPECTED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/render/expected"
                           CALVARIA_RENDER_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_actual")
target_compile_options(render_tests PRIVATE -Wno-missing-field-initializers)
target_link_libraries(render_tests PRIVATE calvaria_test_support calvaria::renderer calvaria::interaction calvaria::planning
                      GTest::gtest_main calvaria_options)
gtest_discover_tests(render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# The interaction layer: camera, scene building (no GPU).
add_executable(interaction_tests interaction/camera_test.cpp interaction/tools_test.cpp interaction/gizmo_test.cpp
                                 interaction/editing_session_test.cpp interaction/implant_preview_test.cpp
                                 interaction/template_tool_test.cpp interaction/slice_view_test.cpp)
target_compile_definitions(interaction_tests PRIVATE CALVARIA_TEST_DATA="${CALVARIA_TEST_DATA}" CALVARIA_ASSETS="${CALVARIA_ASSETS}")
target_link_libraries(interaction_tests PRIVATE calvaria_test_support calvaria::interaction GTest::gtest_main calvaria_options)
gtest_discover_tests(interaction_tests PROPERTIES LABELS interaction DISCOVERY_TIMEOUT 60)

# The simulated headset through the Khronos loader (label xr, as the VR tests).
find_package(Vulkan REQUIRED)
add_executable(xr_runtime_tests xr/simulated_runtime_test.cpp)
target_compile_definitions(xr_runtime_tests PRIVATE CALVARIA_SIMULATED_XR_MANIFEST="${CALVARIA_SIMULATED_XR_MANIFEST}")
target_compile_options(xr_runtime_tests PRIVATE -Wno-missing-field-initializers)
target_link_libraries(xr_runtime_tests PRIVATE OpenXR::openxr_loader Vulkan::Vulkan nlohmann_json::nlohmann_json GTest::gtest_main
                      calvaria_options)
add_dependencies(xr_runtime_tests calvaria_simulated_xr)
gtest_discover_tests(xr_runtime_tests PROPERTIES LABELS xr DISCOVERY_TIMEOUT 60)

# A client we did not write: Debian's hello_xr runs a few hundred frames against the simulated headset.
find_program(HELLO_XR hello_xr REQUIRED)
add_test(NAME xr_hello_xr COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/xr/hello_xr_check.sh" "${HELLO_XR}" "${CALVARIA_SIMULATED_XR_MANIFEST}")
set_tests_properties(xr_hello_xr PROPERTIES LABELS xr TIMEOUT 300)

# `calvaria vr` in the simulated headset: a scripted session, golden eye images in xr/expected/.
add_test(NAME xr_vr_session COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/xr/vr_session_check.sh" "$<TARGET_FILE:calvaria>"
         "${CALVARIA_SIMULATED_XR_MANIFEST}" "${CALVARIA_ASSETS}")
set_tests_properties(xr_vr_session PROPERTIES LABELS xr TIMEOUT 300)

# Where the skull goes in the room and each eye's camera onto it (no runtime needed).
add_executable(xr_tests xr/world_placement_test.cpp)
target_link_libraries(xr_tests PRIVATE calvaria::xr GTest::gtest_main calvaria_options)
gtest_discover_tests(xr_tests PROPERTIES LABELS xr DISCOVERY_TIMEOUT 60)
