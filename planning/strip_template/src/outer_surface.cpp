#include "calvaria/planning/strip_template/outer_surface.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/half_edge_table.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

namespace {

bool isExcluded(const std::vector<char>& excluded, int face) { return !excluded.empty() && excluded[static_cast<std::size_t>(face)]; }

}  // namespace

std::vector<char> facesOnPlanes(const TriMesh& segment, std::span<const Plane> planes, double offset) {
  constexpr double kOnPlaneMm = 1e-3;
  std::vector<char> on(static_cast<std::size_t>(segment.F.rows()), 0);
  for (Eigen::Index f = 0; f < segment.F.rows(); ++f)
    for (const Plane& plane : planes) {
      bool all = true;
      for (int k = 0; k < 3 && all; ++k)
        all = std::abs(std::abs(plane.signedDistance(segment.V.row(segment.F(f, k)).transpose())) - offset) < kOnPlaneMm;
      if (all) on[static_cast<std::size_t>(f)] = 1;
    }
  return on;
}

int outermostFace(const TriMesh& segment, const Eigen::Vector3d& centre, const std::vector<char>& excluded) {
  if (segment.empty()) throw Error("outer surface: the segment has no faces");
  const Eigen::MatrixX3d normals = faceNormals(segment);
  int best = 0;
  double farthest = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < static_cast<int>(segment.F.rows()); ++f) {
    if (isExcluded(excluded, f)) continue;
    const double out = (faceCentroid(segment, f) - centre).dot(normals.row(f).transpose());
    if (out > farthest) farthest = out, best = f;
  }
  return best;
}

OuterSurface growOuterSurface(const TriMesh& segment, const Eigen::Vector3d& centre, const OuterSurfaceOptions& options) {
  if (segment.empty()) throw Error("outer surface: the segment has no faces");
  if (!(options.thresholdDegrees > 0.0 && options.thresholdDegrees < 180.0))
    throw Error(fmt::format("outer surface: the growing threshold must lie between 0 and 180 degrees, not {}", options.thresholdDegrees));
  const int faceCount = static_cast<int>(segment.F.rows());
  OuterSurface grown;
  if (!options.excludedFaces.empty() && options.excludedFaces.size() != static_cast<std::size_t>(faceCount))
    throw Error(fmt::format("outer surface: {} faces are flagged as excluded, the segment has {}", options.excludedFaces.size(), faceCount));
  grown.seedFace = options.seedFace ? *options.seedFace : outermostFace(segment, centre, options.excludedFaces);
  if (grown.seedFace < 0 || grown.seedFace >= faceCount)
    throw Error(fmt::format("outer surface: the seed face {} is not one of the segment's {} faces", grown.seedFace, faceCount));
  if (isExcluded(options.excludedFaces, grown.seedFace))
    throw Error(fmt::format("outer surface: the seed face {} is a cut face, not bone surface", grown.seedFace));

  // Faces across each edge: neighbours of a face are the other faces of its edges' runs.
  const std::vector<detail::HalfEdge> edges = detail::sortedHalfEdges(segment);
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(faceCount));
  detail::forEachEdge(edges, [&](std::size_t first, std::size_t last) {
    for (std::size_t a = first; a < last; ++a)
      for (std::size_t b = first; b < last; ++b)
        if (edges[a].face != edges[b].face) neighbours[static_cast<std::size_t>(edges[a].face)].push_back(edges[b].face);
  });

  // Growing breadth first; a face's normal is compared with the one it is reached from, so that the
  // curved outer table is followed however far it turns, but no sharp edge is crossed.
  const Eigen::MatrixX3d normals = faceNormals(segment);
  const double cosThreshold = std::cos(options.thresholdDegrees * EIGEN_PI / 180.0);
  std::vector<char> taken(static_cast<std::size_t>(faceCount), 0);
  std::vector<int> queue{grown.seedFace};
  taken[static_cast<std::size_t>(grown.seedFace)] = 1;
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const int face = queue[next];
    for (const int other : neighbours[static_cast<std::size_t>(face)]) {
      if (taken[static_cast<std::size_t>(other)] || isExcluded(options.excludedFaces, other)) continue;
      if (normals.row(face).dot(normals.row(other)) < cosThreshold) continue;
      taken[static_cast<std::size_t>(other)] = 1;
      queue.push_back(other);
    }
  }

  std::vector<int> dropped;
  for (int f = 0; f < faceCount; ++f) (taken[static_cast<std::size_t>(f)] ? grown.faces : dropped).push_back(f);
  grown.surface = segment;
  removeFaces(grown.surface, dropped);
  removeUnusedVertices(grown.surface);
  grown.area = surfaceArea(grown.surface);
  return grown;
}

OuterSurface coveringOuterSurface(const TriMesh& bone, const OuterSurface& grown, double distanceMm) {
  if (grown.surface.F.rows() == 0) throw Error("the grown outer surface is empty");
  const SurfaceIndex index(grown.surface);
  constexpr double kBesideBorderMm = 0.3;
  OuterSurface covering;
  std::vector<int> dropped;
  for (Eigen::Index f = 0; f < bone.F.rows(); ++f) {
    const Eigen::Vector3d a = bone.V.row(bone.F(f, 0)), b = bone.V.row(bone.F(f, 1)), c = bone.V.row(bone.F(f, 2));
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    const auto nearest = index.closestPoint(centroid, distanceMm);
    bool covers = false;
    if (nearest) {
      // Over the grown surface, not beside its border: the way to it runs along the nearest face's
      // normal. Past the border (beyond the saw cut) it runs along the surface to the border's edge.
      const TriMesh& g = grown.surface;
      const Eigen::Vector3d ga = g.V.row(g.F(nearest->face, 0)), gb = g.V.row(g.F(nearest->face, 1)), gc = g.V.row(g.F(nearest->face, 2));
      const Eigen::Vector3d n = (gb - ga).cross(gc - ga).normalized();
      const Eigen::Vector3d offset = centroid - nearest->point;
      covers = (offset - offset.dot(n) * n).norm() <= kBesideBorderMm;
    }
    (covers ? covering.faces : dropped).push_back(static_cast<int>(f));
  }
  if (covering.faces.empty()) throw Error(fmt::format("no face of the outer bone surface lies within {:g} mm of the segment's outside", distanceMm));
  covering.surface = bone;
  removeFaces(covering.surface, dropped);
  removeUnusedVertices(covering.surface);
  covering.area = surfaceArea(covering.surface);
  return covering;
}

}  // namespace calvaria
