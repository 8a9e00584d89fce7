# Google Benchmark programs. Build the release preset and run, e.g.:
#   build/release/bench/mesh_io_bench
find_package(benchmark REQUIRED)

add_executable(mesh_io_bench mesh_io_bench.cpp)
target_link_libraries(mesh_io_bench PRIVATE calvaria::planning calvaria_test_support benchmark::benchmark calvaria_options)

add_executable(mesh_from_volume_bench mesh_from_volume_bench.cpp)
target_compile_definitions(mesh_from_volume_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(mesh_from_volume_bench PRIVATE calvaria::planning benchmark::benchmark calvaria_options)

add_executable(implant_reference_bench implant_reference_bench.cpp)
target_compile_definitions(implant_reference_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(implant_reference_bench PRIVATE calvaria::planning benchmark::benchmark calvaria_options)

# Not a Google Benchmark: a 512 x 512 x 300 DICOM series read, its time and the reader's peak memory.
add_executable(dicom_read_bench dicom_read_bench.cpp)
target_compile_definitions(dicom_read_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(dicom_read_bench PRIVATE calvaria::planning calvaria_test_support calvaria_options)

# Not a Google Benchmark: prints the implant accuracy table (see the comment at its top).
add_executable(implant_accuracy implant_accuracy.cpp varied_accuracy.cpp)
target_compile_definitions(implant_accuracy PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets"
                           CALVARIA_VTK_MESHER="${CMAKE_CURRENT_SOURCE_DIR}/vtk_mesh_mask.py")
target_link_libraries(implant_accuracy PRIVATE calvaria::planning calvaria_test_support calvaria_options)

# Not a Google Benchmark: prints the plate accuracy table (see the comment at its top).
add_executable(plate_accuracy plate_accuracy.cpp plate_varied.cpp)
target_compile_definitions(plate_accuracy PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets"
                           CALVARIA_VTK_MESHER="${CMAKE_CURRENT_SOURCE_DIR}/vtk_mesh_mask.py")
target_link_libraries(plate_accuracy PRIVATE calvaria::planning calvaria_test_support calvaria_options)

# The renderer's frame times against a plain Lambert renderer (see render_bench.cpp).
set(spirv_files)
calvaria_shader(lambert.vert lambert.vert)
calvaria_shader(lambert.frag lambert.frag)
calvaria_shader(lambert_multiview.vert lambert_multiview.vert)
add_custom_target(calvaria_bench_shaders DEPENDS ${spirv_files})
add_executable(render_bench render_bench.cpp lambert_baseline.cpp)
add_dependencies(render_bench calvaria_bench_shaders)
target_include_directories(render_bench PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
target_compile_definitions(render_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_compile_options(render_bench PRIVATE -Wno-missing-field-initializers)
target_link_libraries(render_bench PRIVATE calvaria::renderer calvaria::interaction calvaria::planning calvaria_options)

# Picking latency through the scene index (see pick_bench.cpp).
add_executable(pick_bench pick_bench.cpp)
target_compile_definitions(pick_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(pick_bench PRIVATE calvaria::interaction calvaria::planning calvaria_options)

# Plane cuts and cut paths on the bundled skulls (see cut_bench.cpp).
add_executable(cut_bench cut_bench.cpp)
target_compile_definitions(cut_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets" CALVARIA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(cut_bench PRIVATE calvaria::planning nlohmann_json::nlohmann_json calvaria_options)

# How soon the implant preview follows a marker drag (see implant_preview_bench.cpp).
add_executable(implant_preview_bench implant_preview_bench.cpp)
target_compile_definitions(implant_preview_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(implant_preview_bench PRIVATE calvaria::interaction calvaria::planning calvaria_options)

# Strip templates on the bundled template plan's segments (see template_bench.cpp).
add_executable(template_bench template_bench.cpp)
target_compile_definitions(template_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(template_bench PRIVATE calvaria::planning calvaria_options)

# What an edit costs the editing session on the template plan (see editing_session_bench.cpp).
add_executable(editing_session_bench editing_session_bench.cpp)
target_compile_definitions(editing_session_bench PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(editing_session_bench PRIVATE calvaria::interaction calvaria::planning calvaria_options)

# Not a Google Benchmark: the outer bone surface from contours against the iso-surface (see its top).
add_executable(outer_surface_accuracy outer_surface_accuracy.cpp)
target_compile_definitions(outer_surface_accuracy PRIVATE CALVARIA_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(outer_surface_accuracy PRIVATE calvaria::planning calvaria_test_support calvaria_options)
