#include "calvaria/planning/cutting/bone_cut.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/plane_cut.hpp"
#include "solid_parts.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"

namespace calvaria {
namespace {

// Cuts every piece with `cutOne`, keeping the parts and adding up the kerf and cap figures.
template <typename CutOne>
std::vector<TriMesh> cutEveryPiece(const std::vector<TriMesh>& pieces, BoneCut& result, CutOne cutOne) {
  std::vector<TriMesh> next;
  for (const TriMesh& piece : pieces) {
    PieceCut cut = cutOne(piece);
    result.kerfVolume += cut.kerfVolume;
    result.capArea += cut.capArea;
    for (TriMesh& part : cut.parts) next.push_back(std::move(part));
  }
  return next;
}

}  // namespace

BoneCut cutBone(const TriMesh& closed, std::span<const Plane> planes, std::span<const CutPath> paths, const BoneCutOptions& options) {
  if (!std::isfinite(options.kerfMm) || options.kerfMm < 0.0) throw Error(fmt::format("cut: the kerf must be 0 mm or more, not {}", options.kerfMm));
  if (!isWatertight(closed)) throw Error("cut: the mesh is not watertight (closed, manifold and consistently oriented)");
  BoneCut result;
  std::vector<TriMesh> pieces = solidParts(closed);
  for (const Plane& plane : planes)
    pieces = cutEveryPiece(pieces, result, [&](const TriMesh& piece) { return cutPieceByPlane(piece, plane, options.kerfMm); });
  if (!paths.empty()) {
    // Paths are drawn on the bone as it was before any cut, so that is the surface they follow.
    const SurfaceIndex bone(closed);
    for (const CutPath& path : paths) {
      const TriMesh kerf = sawKerfAlongPath(bone, path, options.kerfMm, options.path);
      pieces = cutEveryPiece(pieces, result, [&](const TriMesh& piece) { return cutPieceByKerf(piece, kerf); });
    }
  }
  std::vector<std::pair<double, std::size_t>> bySize;
  for (std::size_t k = 0; k < pieces.size(); ++k) bySize.emplace_back(signedVolume(pieces[k]), k);
  std::stable_sort(bySize.begin(), bySize.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [volume, k] : bySize) {
    if (volume < options.smallestSegmentMm3) {
      result.droppedVolume += volume;
      ++result.droppedSegments;
      continue;
    }
    result.segments.push_back(std::move(pieces[k]));
    result.volumes.push_back(volume);
  }
  return result;
}

}  // namespace calvaria
