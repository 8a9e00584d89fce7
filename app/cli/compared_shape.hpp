#pragma once
// What `calvaria compare` and `calvaria postop` measure: a mesh, a point cloud, or a volume (a CT, a
// mask) meshed at a threshold.

#include <optional>
#include <string>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria::app {

// A volume meshed for a comparison keeps every piece at least this large (a skull and its moved
// segments), and drops the specks of noise.
inline constexpr double kSmallestVolumePieceMm3 = 100.0;

// `iso`: the threshold for a volume; none: 300 HU for a CT, 0.5 for a mask.
TriMesh readComparedShape(const std::string& path, std::optional<double> iso);

}  // namespace calvaria::app
