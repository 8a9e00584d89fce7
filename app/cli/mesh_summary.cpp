#include "mesh_summary.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace calvaria::app {

std::string describeMesh(const MeshStatistics& s) {
  const Eigen::Vector3d size = s.bounds.size();
  std::string text;
  text += fmt::format("  triangles        {}\n", s.faces);
  text += fmt::format("  vertices         {}\n", s.vertices);
  text += fmt::format("  components       {}\n", s.components);
  text += fmt::format("  watertight       {}\n", s.watertight ? "yes" : "no");
  text += fmt::format("  boundary loops   {} ({} boundary edges)\n", s.boundaryLoops, s.boundaryEdges);
  text += fmt::format("  non-manifold     {} edges\n", s.nonManifoldEdges);
  text += fmt::format("  mis-oriented     {} edges\n", s.inconsistentEdges);
  text += fmt::format("  degenerate       {} faces\n", s.degenerateFaces);
  text += fmt::format("  bounding box     min ({:.2f}, {:.2f}, {:.2f})  max ({:.2f}, {:.2f}, {:.2f}) mm\n", s.bounds.min.x(),
                      s.bounds.min.y(), s.bounds.min.z(), s.bounds.max.x(), s.bounds.max.y(), s.bounds.max.z());
  text += fmt::format("  size             {:.2f} x {:.2f} x {:.2f} mm (L-R x A-P x S-I)\n", size.x(), size.y(), size.z());
  text += fmt::format("  area             {:.2f} mm² ({:.2f} cm²)\n", s.area, s.area / 100.0);
  text += fmt::format("  volume           {:.2f} mm³ ({:.2f} cm³){}\n", s.volume, s.volume / 1000.0,
                      s.watertight ? "" : "  (not closed: only indicative)");
  return text;
}

std::string describeVolume(const Volume& v) {
  double lowest = v.voxelCount() ? v.value(std::size_t{0}) : 0.0, highest = lowest;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) {
    lowest = std::min(lowest, v.value(i));
    highest = std::max(highest, v.value(i));
  }
  std::string text;
  text += fmt::format("  voxels           {} x {} x {} ({})\n", v.size[0], v.size[1], v.size[2], scalarTypeName(v.type));
  text += fmt::format("  spacing          {:.4g} x {:.4g} x {:.4g} mm\n", v.spacing.x(), v.spacing.y(), v.spacing.z());
  text += fmt::format("  origin           ({:.3f}, {:.3f}, {:.3f}) mm, LPS\n", v.origin.x(), v.origin.y(), v.origin.z());
  text += fmt::format("  direction        i ({:.3f}, {:.3f}, {:.3f})  j ({:.3f}, {:.3f}, {:.3f})  k ({:.3f}, {:.3f}, {:.3f})\n",
                      v.direction(0, 0), v.direction(1, 0), v.direction(2, 0), v.direction(0, 1), v.direction(1, 1),
                      v.direction(2, 1), v.direction(0, 2), v.direction(1, 2), v.direction(2, 2));
  const bool hu = v.units == VoxelUnits::Hounsfield;
  text += fmt::format("  values           {:.6g} .. {:.6g}{}\n", lowest, highest, hu ? " HU" : "");
  text += fmt::format("  bone threshold   {} (the default of mesh-from-volume: {})\n", defaultBoneThreshold(v),
                      hu ? "a CT in Hounsfield units" : "a mask; give --iso for a CT stored otherwise");
  return text;
}

}  // namespace calvaria::app
