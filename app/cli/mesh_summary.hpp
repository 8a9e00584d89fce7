#pragma once
// Human-readable summaries of meshes and volumes, shared by `info`, `convert` and `mesh-from-volume`.

#include <string>

#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/volume/volume.hpp"

namespace calvaria::app {

std::string describeMesh(const MeshStatistics& stats);
std::string describeVolume(const Volume& volume);

}  // namespace calvaria::app
