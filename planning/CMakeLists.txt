# The shared planning core: geometry, file formats and the Plan document. No GPU, no window.
#
# One library per room, named for what a surgeon or engineer looks for. A room's public headers are
# <room>/include/calvaria/planning/<room>/, its private ones sit beside its sources in <room>/src/.
# A room links only the rooms it builds on, so a dependency pointing upward fails to link:
#
#   common                          errors, report numbers
#   geometry  mesh                  planes, polylines, splines, 2D triangulation; TriMesh and its tools
#   spatial   volume                ray and nearest-point indexes (Embree, k-d tree); 3D images, iso-surfaces
#   io                              mesh and volume files (DICOM, NIfTI, NRRD, MetaImage), atomic writes, SHA-256
#   cutting                         plane cuts, cut paths, kerf, sections, osteotomy reports
#   ct                              slice contours, the outer-contour filter, periodic splines, the outer surface's quads
#   implant   strip_template        the product families: implants, strip templates,
#   plate                           cranioplasty plates and their hydroforming dies
#   compare                         deviation analysis: thinning, ICP, closest-point statistics, their pages
#   plan                            the Plan document, its products and `calvaria run`

find_package(PkgConfig REQUIRED)
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET cairo)  # the printed templates

# planning_room(ROOM SOURCES src/a.cpp ... ROOMS rooms it builds on PRIVATE libraries its sources use)
function(planning_room room)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;ROOMS;PUBLIC;PRIVATE")
  set(target planning_${room})
  list(TRANSFORM ARG_ROOMS PREPEND planning_)
  if(ARG_SOURCES)
    list(TRANSFORM ARG_SOURCES PREPEND ${room}/)
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${room}/include PRIVATE ${room}/src)
    target_link_libraries(${target} PUBLIC Eigen3::Eigen ${ARG_ROOMS} ${ARG_PUBLIC}
                          PRIVATE calvaria_options fmt::fmt ${ARG_PRIVATE})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${room}/include)
    target_link_libraries(${target} INTERFACE Eigen3::Eigen ${ARG_ROOMS} ${ARG_PUBLIC})
  endif()
endfunction()

planning_room(common PUBLIC nlohmann_json::nlohmann_json)

planning_room(geometry ROOMS common
  SOURCES src/plane_fit.cpp src/polyline.cpp src/thin_plate_spline.cpp src/nested_cdt.cpp src/grown_polygon.cpp
  PRIVATE CGAL::CGAL)

planning_room(mesh ROOMS common
  SOURCES src/tri_mesh.cpp src/mesh_topology.cpp src/mesh_repair.cpp src/mesh_simplify.cpp src/mesh_boolean.cpp
          src/short_edge_collapse.cpp src/primitive_meshes.cpp src/surface_sampling.cpp src/self_intersection.cpp src/shell_thickening.cpp
          src/cgal_surface_mesh.cpp
  PRIVATE CGAL::CGAL)

planning_room(spatial ROOMS mesh
  SOURCES src/surface_index.cpp src/scene_index.cpp src/embree_device.cpp
  PRIVATE embree Threads::Threads)

planning_room(volume ROOMS mesh
  SOURCES src/volume.cpp src/volume_filter.cpp src/mesh_from_volume.cpp src/volume_slice.cpp)

planning_room(io ROOMS mesh volume
  SOURCES src/file_io.cpp src/sha256.cpp src/mesh_io.cpp src/stl_io.cpp src/obj_io.cpp src/ply_io.cpp
          src/nrrd_io.cpp src/metaimage_io.cpp src/nifti_io.cpp src/dicom_series.cpp src/volume_io.cpp src/number_table.cpp
          src/segmentation_nrrd.cpp
  PRIVATE Teem::teem ZLIB::ZLIB OpenSSL::Crypto gdcmMSFF Nifti::nifti2)

planning_room(cutting ROOMS geometry mesh spatial
  SOURCES src/plane_cut.cpp src/cut_path.cpp src/bone_cut.cpp src/solid_parts.cpp src/plane_section.cpp
          src/cut_report.cpp
  PRIVATE CGAL::CGAL)

planning_room(ct ROOMS geometry mesh spatial volume cutting
  SOURCES src/slice_contours.cpp src/internal_loops.cpp src/outer_contour_filter.cpp src/periodic_spline.cpp src/quad_surface.cpp
          src/outer_bone_surface.cpp src/outer_table_agreement.cpp src/outer_surface_report_object.cpp
  PRIVATE CGAL::CGAL)

planning_room(implant ROOMS geometry mesh spatial volume io
  SOURCES src/defect.cpp src/defect_tool.cpp src/defect_finder.cpp src/symmetry_plane.cpp src/reference_method.cpp
          src/reference_surface.cpp src/bent_sphere_reference.cpp src/implant_marker.cpp src/marker_proposal.cpp
          src/marker_smoothing.cpp src/marker_triangulation.cpp src/implant_solid.cpp src/implant_design.cpp
          src/implant_report.cpp src/solid_comparison.cpp
  PRIVATE CGAL::CGAL Threads::Threads)

planning_room(strip_template ROOMS geometry mesh spatial io cutting
  SOURCES src/outer_surface.cpp src/strip_template.cpp src/template_unfolding.cpp src/template_mesh.cpp
          src/template_positioning.cpp src/template_printout.cpp
  PRIVATE CGAL::CGAL PkgConfig::cairo)

planning_room(plate ROOMS geometry mesh spatial io
  SOURCES src/cranioplasty_plate.cpp src/hydroforming_die.cpp src/plate_report_object.cpp src/plate_drawing.cpp
          src/plate_drawing_files.cpp
  PRIVATE CGAL::CGAL)

planning_room(compare ROOMS geometry mesh spatial io
  SOURCES src/rigid_motion.cpp src/grid_thinning.cpp src/surface_distance.cpp src/landmark_alignment.cpp src/icp_alignment.cpp
          src/deviation_statistics.cpp src/surface_comparison.cpp src/comparison_report.cpp src/comparison_page.cpp
  PRIVATE PkgConfig::cairo Threads::Threads)

planning_room(plan ROOMS geometry mesh spatial volume io cutting ct implant strip_template plate compare
  SOURCES src/postop_matching.cpp src/plan.cpp src/plan_entities.cpp src/plan_products.cpp src/plan_reader.cpp src/plan_references.cpp
          src/plan_writer.cpp src/plan_evaluation.cpp src/plan_run.cpp src/osteotomy_cuts.cpp src/segment_template.cpp src/implant_plan.cpp src/plan_from_scan.cpp
          src/products/clean_mesh_product.cpp src/products/mesh_from_volume_product.cpp
          src/products/defect_product.cpp src/products/implant_product.cpp src/products/osteotomy_product.cpp
          src/products/strip_template_product.cpp src/products/plate_product.cpp src/products/outer_surface_product.cpp)

# The whole core, for the layers above it.
add_library(planning INTERFACE)
target_link_libraries(planning INTERFACE planning_plan planning_compare planning_ct)
add_library(calvaria::planning ALIAS planning)

# GCC 12 reports false -Wmaybe-uninitialized positives inside CGAL's filtered predicates and Boost.Geometry.
set_source_files_properties(mesh/src/mesh_boolean.cpp mesh/src/mesh_simplify.cpp mesh/src/cgal_surface_mesh.cpp
                            mesh/src/short_edge_collapse.cpp mesh/src/self_intersection.cpp implant/src/marker_triangulation.cpp
                            strip_template/src/template_mesh.cpp strip_template/src/template_unfolding.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The exact geometry (CGAL's corefinement and self-intersection tests, the cut paths' kerf) is
# optimised in every build, assertions kept: the thousand random cuts of the tests take minutes
# instead of a quarter of an hour in the Debug build.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_property(SOURCE mesh/src/mesh_boolean.cpp mesh/src/self_intersection.cpp cutting/src/cut_path.cpp
               cutting/src/plane_cut.cpp geometry/src/nested_cdt.cpp spatial/src/surface_index.cpp
               APPEND PROPERTY COMPILE_OPTIONS -O2)
endif()
