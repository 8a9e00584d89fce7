#pragma once
// The bundled CT skull meshed as the demo does, at a chosen triangle count: the mesh the benchmarks
// measure on (300,000 triangles as the demo, 1,000,000 for a finer one).

#include <filesystem>

#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace calvaria::bench {

inline TriMesh ctSkull(long long triangles) {
  MeshFromVolumeOptions options;
  options.iso = 0.5;
  options.smoothingSigmaMm = 1.0;
  options.largestComponentOnly = true;
  options.targetTriangles = triangles;
  return meshFromVolume(readVolume(std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd"), options).mesh;
}

}  // namespace calvaria::bench
