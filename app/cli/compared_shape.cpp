#include "compared_shape.hpp"

#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace calvaria::app {

TriMesh readComparedShape(const std::string& path, std::optional<double> iso) {
  if (!isVolumePath(path)) return readMeshOrPointCloud(path);
  const Volume volume = readVolume(path);
  MeshFromVolumeOptions options;
  options.iso = iso ? *iso : defaultBoneThreshold(volume);
  options.minComponentVolume = kSmallestVolumePieceMm3;
  TriMesh mesh = meshFromVolume(volume, options).mesh;
  if (mesh.F.rows() == 0) throw FileError(path, fmt::format("has no surface at the threshold {:g}", options.iso));
  return mesh;
}

}  // namespace calvaria::app
