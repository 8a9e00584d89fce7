# The shared planning core: geometry, file formats and the Plan document. No GPU, no window.
add_library(planning
  src/file_io.cpp
  src/tri_mesh.cpp
  src/mesh_topology.cpp
  src/mesh_repair.cpp
  src/mesh_io.cpp
  src/stl_io.cpp
  src/obj_io.cpp
  src/ply_io.cpp
  src/volume.cpp
  src/volume_filter.cpp
  src/nrrd_io.cpp
  src/metaimage_io.cpp
  src/mesh_from_volume.cpp
  src/sha256.cpp
  src/primitive_meshes.cpp
  src/cgal_surface_mesh.cpp
  src/mesh_boolean.cpp
  src/mesh_simplify.cpp
  src/defect.cpp
  src/surface_sampling.cpp
  src/symmetry_plane.cpp
  src/plane_section.cpp
  src/outer_surface.cpp
  src/shell_thickening.cpp
  src/plane_cut.cpp
  src/cut_path.cpp
  src/bone_cut.cpp
  src/solid_parts.cpp
  src/osteotomy_cuts.cpp
  src/plane_fit.cpp
  src/polyline.cpp
  src/strip_template.cpp
  src/template_unfolding.cpp
  src/template_mesh.cpp
  src/template_positioning.cpp
  src/template_printout.cpp
  src/segment_template.cpp
  src/cut_report.cpp
  src/template_surface.cpp
  src/thin_plate_spline.cpp
  src/bent_sphere_template.cpp
  src/surface_index.cpp
  src/scene_index.cpp
  src/embree_device.cpp
  src/marker_proposal.cpp
  src/marker_smoothing.cpp
  src/marker_triangulation.cpp
  src/nested_cdt.cpp
  src/self_intersection.cpp
  src/implant_solid.cpp
  src/defect_finder.cpp
  src/implant_design.cpp
  src/implant_report.cpp
  src/solid_comparison.cpp
  src/plan_json.cpp
  src/plan_run.cpp
  src/products/clean_mesh_product.cpp
  src/products/mesh_from_volume_product.cpp
  src/products/defect_product.cpp
  src/products/implant_product.cpp
  src/products/osteotomy_product.cpp
  src/products/strip_template_product.cpp
  src/implant_plan.cpp
  src/template_method.cpp
  src/implant_marker.cpp
)
add_library(calvaria::planning ALIAS planning)
find_package(PkgConfig REQUIRED)
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET cairo)  # the printed templates
# GCC 12 reports false -Wmaybe-uninitialized positives inside CGAL's filtered predicates and Boost.Geometry.
set_source_files_properties(src/mesh_boolean.cpp src/mesh_simplify.cpp src/cgal_surface_mesh.cpp src/self_intersection.cpp src/marker_triangulation.cpp src/template_mesh.cpp src/template_unfolding.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The exact geometry (CGAL's corefinement and self-intersection tests, the cut paths' kerf) is
# optimised in every build, assertions kept: the thousand random cuts of the tests take minutes
# instead of a quarter of an hour in the Debug build.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_property(SOURCE src/mesh_boolean.cpp src/self_intersection.cpp src/cut_path.cpp src/plane_cut.cpp src/nested_cdt.cpp
               src/surface_index.cpp APPEND PROPERTY COMPILE_OPTIONS -O2)
endif()
target_include_directories(planning PUBLIC include PRIVATE src)
target_link_libraries(planning
  PUBLIC Eigen3::Eigen
  PRIVATE calvaria_options PkgConfig::cairo Teem::teem ZLIB::ZLIB OpenSSL::Crypto nlohmann_json::nlohmann_json CGAL::CGAL embree fmt::fmt Threads::Threads)
