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
)
add_library(calvaria::planning ALIAS planning)
target_include_directories(planning PUBLIC include PRIVATE src)
target_link_libraries(planning
  PUBLIC Eigen3::Eigen
  PRIVATE calvaria_options)
