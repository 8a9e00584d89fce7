#include "calvaria/planning/implant/implant_solid.hpp"

#include <fmt/format.h>

#include <cmath>
#include <unordered_map>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/marker_triangulation.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {
namespace {

MarkerSurface surfaceOf(const std::vector<ImplantMarker>& placed, const std::vector<ImplantMarker>& positions, MarkerSide side,
                        const DefectPatch& patch) {
  std::unordered_map<std::string, Eigen::Vector3d> moved;
  for (const ImplantMarker& marker : positions) moved[marker.id] = marker.position;
  const std::vector<ImplantMarker> markers = markersOf(placed, side);
  Eigen::MatrixX3d vertices(static_cast<Eigen::Index>(markers.size()), 3);
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const auto found = moved.find(markers[i].id);
    vertices.row(static_cast<Eigen::Index>(i)) = (found != moved.end() ? found->second : markers[i].position).transpose();
  }
  return triangulateMarkers(markers, vertices, patch);
}

double loopLength(const TriMesh& mesh, const std::vector<int>& loop) {
  double length = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) length += (mesh.V.row(loop[(k + 1) % loop.size()]) - mesh.V.row(loop[k])).norm();
  return length;
}

// The side wall between the outside border loop and the inside one (both counter-clockwise seen from
// outside): pairwise when both have as many edge markers, else by walking both loops in step of
// their arc length fractions.
void zipBorders(TriMesh& solid, const std::vector<int>& outer, std::vector<int> inner, std::vector<int>& faces) {
  if (outer.size() == inner.size()) {  // markers placed in pairs (as proposed): marker k faces marker k
    const std::size_t n = outer.size();
    for (std::size_t k = 0; k < n; ++k) {
      faces.insert(faces.end(), {outer[(k + 1) % n], outer[k], inner[k]});
      faces.insert(faces.end(), {outer[(k + 1) % n], inner[k], inner[(k + 1) % n]});
    }
    return;
  }
  Eigen::Index start = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < inner.size(); ++k) {
    const double d = (solid.V.row(inner[k]) - solid.V.row(outer[0])).squaredNorm();
    if (d < nearest) nearest = d, start = static_cast<Eigen::Index>(k);
  }
  std::rotate(inner.begin(), inner.begin() + start, inner.end());
  auto fractions = [&](const std::vector<int>& loop) {
    std::vector<double> at(loop.size() + 1, 0.0);
    const double total = std::max(loopLength(solid, loop), 1e-12);
    for (std::size_t k = 1; k <= loop.size(); ++k)
      at[k] = at[k - 1] + (solid.V.row(loop[k % loop.size()]) - solid.V.row(loop[k - 1])).norm() / total;
    return at;
  };
  const std::vector<double> fo = fractions(outer), fi = fractions(inner);
  std::size_t i = 0, j = 0;
  const std::size_t m = outer.size(), n = inner.size();
  while (i < m || j < n) {
    const bool advanceOuter = j == n || (i < m && fo[i + 1] <= fi[j + 1]);
    if (advanceOuter) {
      faces.insert(faces.end(), {outer[(i + 1) % m], outer[i], inner[j % n]});
      ++i;
    } else {
      faces.insert(faces.end(), {outer[i % m], inner[j], inner[(j + 1) % n]});
      ++j;
    }
  }
}

}  // namespace

ImplantSolid buildImplantSolid(const std::vector<ImplantMarker>& placed, const std::vector<ImplantMarker>& positions,
                               const DefectPatch& patch, const ImplantSolidOptions& options) {
  if (options.thickness && !(*options.thickness > 0.0 && std::isfinite(*options.thickness)))
    throw Error(fmt::format("implant: the thickness must be a positive number of mm, not {}", *options.thickness));
  const MarkerSurface outside = surfaceOf(placed, positions, MarkerSide::Outside, patch);
  MarkerSurface inside;
  if (options.thickness) {
    inside = outside;
    inside.mesh.V -= *options.thickness * vertexNormals(outside.mesh);
  } else {
    if (markersOf(placed, MarkerSide::Inside).empty())
      throw Error("implant: there are no inside markers; place them or give the implant a thickness");
    inside = surfaceOf(placed, positions, MarkerSide::Inside, patch);
  }

  ImplantSolid result;
  result.outerSurface = outside.mesh;
  TriMesh& solid = result.mesh;
  const Eigen::Index no = outside.mesh.V.rows();
  solid.V.resize(no + inside.mesh.V.rows(), 3);
  solid.V << outside.mesh.V, inside.mesh.V;
  std::vector<int> faces;
  for (Eigen::Index f = 0; f < outside.mesh.F.rows(); ++f)
    faces.insert(faces.end(), {outside.mesh.F(f, 0), outside.mesh.F(f, 1), outside.mesh.F(f, 2)});
  for (Eigen::Index f = 0; f < inside.mesh.F.rows(); ++f)  // reversed: the inside surface faces into the head
    faces.insert(faces.end(), {inside.mesh.F(f, 0) + static_cast<int>(no), inside.mesh.F(f, 2) + static_cast<int>(no),
                               inside.mesh.F(f, 1) + static_cast<int>(no)});
  std::vector<int> outerLoop(static_cast<std::size_t>(outside.borderCount)), innerLoop(static_cast<std::size_t>(inside.borderCount));
  for (int k = 0; k < outside.borderCount; ++k) outerLoop[static_cast<std::size_t>(k)] = k;
  for (int k = 0; k < inside.borderCount; ++k) innerLoop[static_cast<std::size_t>(k)] = k + static_cast<int>(no);
  result.sideWallFaceStart = static_cast<Eigen::Index>(faces.size() / 3);
  zipBorders(solid, outerLoop, innerLoop, faces);
  solid.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(faces.data(), static_cast<Eigen::Index>(faces.size() / 3), 3);

  if (!isWatertight(solid)) throw Error("implant: the joined surfaces do not make a closed, consistently oriented solid");
  result.volume = signedVolume(solid);
  if (!(result.volume > 0.0))
    throw Error("implant: the inside surface lies outside the outside surface; check the inside markers or the thickness");
  if (const std::size_t crossings = options.checkSelfIntersections ? selfIntersectingFacePairs(solid) : 0; crossings > 0)
    throw FoldedSolidError(fmt::format("implant: the solid intersects itself ({} pairs of faces cross); the inside and outside markers "
                            "are too close or out of order",
                            crossings));
  result.area = surfaceArea(solid);
  result.outerArea = surfaceArea(outside.mesh);

  const SurfaceIndex insideIndex(inside.mesh);
  result.thicknessMin = std::numeric_limits<double>::infinity();
  for (Eigen::Index v = 0; v < outside.mesh.V.rows(); ++v) {
    const double d = insideIndex.closestPoint(outside.mesh.V.row(v).transpose())->distance;
    result.thicknessMin = std::min(result.thicknessMin, d);
    result.thicknessMax = std::max(result.thicknessMax, d);
  }
  return result;
}

}  // namespace calvaria
