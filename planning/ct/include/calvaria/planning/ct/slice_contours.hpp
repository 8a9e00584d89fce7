#pragma once
// The bone's outline in every slice of a CT or mask, as the contour papers start from (000 and 002,
// figure 2a): marching squares at a threshold, closed polylines with the bone on their left, so that
// an outline round bone runs counter-clockwise seen from the slice normal's tip and the outline of a
// hole in the bone clockwise. And the reverse: any mesh resliced into the same kind of contour set.
//
//   volume   a CT (HU) or a mask, any orientation; slices are taken across one of its voxel axes
//   mesh     a closed triangle mesh; slices are planes along a given normal
//   →        per slice its plane (an LPS frame) and its contours in that plane's 2D coordinates (mm)

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

// A slice's plane: 2D point (x, y) lies at origin + x·u + y·v (LPS, mm); normal = u × v.
struct SliceFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal() const { return u.cross(v); }
  Eigen::Vector3d lift(const Eigen::Vector2d& p) const { return origin + p.x() * u + p.y() * v; }
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {(p - origin).dot(u), (p - origin).dot(v)}; }
};

// A closed polyline (the last point joins the first), bone on its left.
using Contour2d = std::vector<Eigen::Vector2d>;

struct ContourSlice {
  double position = 0.0;  // mm along the set's normal (origin · normal)
  SliceFrame frame;
  std::vector<Contour2d> contours;
};

// Slices in order of increasing position; for a CT's axial slices, from the feet up.
struct ContourSet {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  std::vector<ContourSlice> slices;
  std::size_t contourCount() const;
  // Every contour lifted into LPS, for drawing and files.
  std::vector<std::vector<Eigen::Vector3d>> polylines() const;
};

struct VolumeContourOptions {
  double threshold = kBoneThresholdHu;  // voxel values above it are bone
  // The voxel axis (0 = i, 1 = j, 2 = k) the slices are taken across; by default the one nearest the
  // patient's superior axis (axial slices).
  std::optional<int> sliceAxis;
  int sliceStride = 1;  // every N-th slice
};

ContourSet contoursFromVolume(const Volume& volume, const VolumeContourOptions& options);

// The voxel axis whose direction is nearest LPS z.
int axialVoxelAxis(const Volume& volume);

struct MeshContourOptions {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the slices' normal (need not be unit)
  double spacingMm = 1.0;                             // between slices, starting half a step above the lowest vertex
};

// The mesh cut by parallel planes. Each curve is oriented by its nesting (even depth counter-clockwise),
// so that a closed mesh's contours read as a volume's would.
ContourSet contoursFromMesh(const TriMesh& mesh, const MeshContourOptions& options);

// Signed area (mm²): positive for a counter-clockwise contour.
double signedArea(const Contour2d& contour);
double perimeter(const Contour2d& contour);
// Even-odd point-in-polygon.
bool contains(const Contour2d& contour, const Eigen::Vector2d& point);

}  // namespace calvaria
