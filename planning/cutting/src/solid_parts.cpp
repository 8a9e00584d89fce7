#include "solid_parts.hpp"

#include <memory>

#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

std::vector<TriMesh> solidParts(const TriMesh& closed) {
  std::vector<TriMesh> parts = connectedParts(closed);
  std::vector<double> volume(parts.size());
  bool anyCavity = false;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    volume[k] = signedVolume(parts[k]);
    anyCavity = anyCavity || volume[k] < 0.0;
  }
  if (anyCavity) {
    std::vector<std::unique_ptr<SurfaceIndex>> outward(parts.size());
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (volume[k] > 0.0) outward[k] = std::make_unique<SurfaceIndex>(parts[k]);
    std::vector<bool> joined(parts.size(), false);
    for (std::size_t cavity = 0; cavity < parts.size(); ++cavity) {
      if (volume[cavity] >= 0.0) continue;
      const Eigen::Vector3d inside = parts[cavity].V.row(0);
      std::size_t holder = parts.size();
      for (std::size_t k = 0; k < parts.size(); ++k)
        if (outward[k] && (holder == parts.size() || volume[k] < volume[holder]) && outward[k]->contains(inside)) holder = k;
      if (holder == parts.size()) continue;
      appendMesh(parts[holder], parts[cavity]);
      joined[cavity] = true;
    }
    std::vector<TriMesh> solids;
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (!joined[k]) solids.push_back(std::move(parts[k]));
    parts = std::move(solids);
  }
  return parts;
}

}  // namespace calvaria
