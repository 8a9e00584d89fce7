#pragma once
// A surface coloured by its deviation from another (`calvaria compare`'s colour maps, the viewer on
// request): the diverging map over ±range (blue: inside the other, red: outside) with its colour bar.

#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::interaction {

// Point clouds with more points are drawn with this many, evenly picked.
inline constexpr std::size_t kMostDeviationMarkers = 60000;

// `shape` where it is to be drawn (a mesh, or a point cloud drawn as small balls), one signed value
// per vertex, in mm.
render::Scene deviationScene(const TriMesh& shape, const std::vector<double>& signedPerVertexMm, double rangeMm);

// One value per drawn vertex of `data` (made by meshData from `mesh`) from one per vertex of `mesh`.
std::vector<float> drawnScalars(const TriMesh& mesh, const render::MeshData& data, const std::vector<double>& perVertex);

}  // namespace calvaria::interaction
