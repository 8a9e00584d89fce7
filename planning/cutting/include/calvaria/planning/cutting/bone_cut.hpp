#pragma once
// An osteotomy's cuts, all together: cutting planes first, then cut paths, each across every piece
// the cuts before it made. The segments are watertight and outward, and their volumes, the kerf's
// and the dropped slivers' add up to the bone's.

#include <span>
#include <vector>

#include "calvaria/planning/cutting/cut_path.hpp"
#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct BoneCutOptions {
  double kerfMm = 0.0;  // width of bone the saw takes out, centred on each plane and path
  // Pieces smaller than this (slivers where a plane grazes the bone) are dropped and counted.
  double smallestSegmentMm3 = 1e-3;
  CutPathOptions path;

  bool operator==(const BoneCutOptions&) const = default;
};

struct BoneCut {
  std::vector<TriMesh> segments;  // watertight, outward, largest first
  std::vector<double> volumes;    // mm³, of each segment
  double kerfVolume = 0.0;        // mm³ the saw took out
  double droppedVolume = 0.0;     // mm³ of the dropped slivers
  int droppedSegments = 0;
  double capArea = 0.0;  // mm², of the plane cuts' faces at the planes themselves (kerf-free)
};

// Throws Error when the bone is not watertight, the kerf is negative (or narrower than
// kNarrowestPathKerfMm with a path), or a plane or path is unusable.
BoneCut cutBone(const TriMesh& closed, std::span<const Plane> planes, std::span<const CutPath> paths = {},
                const BoneCutOptions& options = {});

}  // namespace calvaria
