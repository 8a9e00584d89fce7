#pragma once
// Points spread evenly over a surface by area, so that a densely meshed region (a cut face, a
// refined rim) does not outweigh the rest. Deterministic: the same mesh gives the same points.

#include <cstddef>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

// `count` points (count by 3), stratified over the cumulative face area, each placed inside its face
// by a low-discrepancy sequence. Faces listed in `excluded` (a #F mask, optional) get none; the face
// of each point goes to `faceOfPoint` when given.
Eigen::MatrixX3d sampleSurface(const TriMesh& mesh, std::size_t count, const std::vector<bool>* excluded = nullptr,
                               std::vector<int>* faceOfPoint = nullptr);

}  // namespace calvaria
