#pragma once
// A surface coloured by its deviation, drawn from the six anatomical views into
// FOLDER/deviation_<view>.png: the colour maps of `calvaria compare` and `calvaria postop`.

#include <filesystem>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "picture.hpp"

namespace calvaria::app {

// `shape` where it is drawn, one signed deviation per vertex (mm), the colour map over ±rangeMm.
std::vector<std::filesystem::path> writeDeviationViews(PictureWriter& pictures, const TriMesh& shape, const std::vector<double>& signedPerVertexMm,
                                                       double rangeMm, const std::filesystem::path& folder);

}  // namespace calvaria::app
