#pragma once
// A surface coloured by its deviation, drawn from the six anatomical views into
// FOLDER/deviation_<view>.png: the colour maps of `calvaria compare` and `calvaria postop`.

#include <filesystem>
#include <string>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "picture.hpp"

namespace calvaria::app {

// `shape` where it is drawn, one signed deviation per vertex (mm), the colour map over ±rangeMm.
std::vector<std::filesystem::path> writeDeviationViews(PictureWriter& pictures, const TriMesh& shape, const std::vector<double>& signedPerVertexMm,
                                                       double rangeMm, const std::filesystem::path& folder);

// What `calvaria view A --deviation-from B` shows: A (moved onto B by ICP with `align`) coloured by
// its signed deviation from B, B see-through beside it; prints the deviations' figures.
render::Scene deviationSceneOfFiles(const std::string& a, const std::string& b, bool align);

}  // namespace calvaria::app
