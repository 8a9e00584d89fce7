#pragma once
// One spatial index over a triangle mesh for everything that asks "where does this ray meet the
// surface" or "which surface point is nearest": marker placement, defect search, accuracy figures,
// and picking in the tools. Embree's BVH lives behind this interface, in the .cpp.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct SurfaceHit {
  double distance = 0.0;                               // along the ray, mm
  Eigen::Index face = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit normal of the face hit (outward for an outward mesh)
};

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Index face = -1;
  double distance = 0.0;  // from the query, mm
};

class SurfaceIndex {
 public:
  // Copies the mesh; the index stays valid when the caller's mesh changes or goes away.
  explicit SurfaceIndex(const TriMesh& mesh);
  ~SurfaceIndex();
  SurfaceIndex(SurfaceIndex&&) noexcept;
  SurfaceIndex& operator=(SurfaceIndex&&) noexcept;

  const TriMesh& mesh() const;

  // The first face the ray origin + t·direction meets for minDistance <= t <= maxDistance.
  // `direction` need not be unit length; distances are in mm along the unit direction.
  std::optional<SurfaceHit> firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                     double maxDistance = std::numeric_limits<double>::infinity(),
                                     double minDistance = 0.0) const;

  // Every face the ray meets up to maxDistance, nearest first.
  std::vector<SurfaceHit> allHits(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                  double maxDistance = std::numeric_limits<double>::infinity()) const;

  // The nearest surface point; nullopt when nothing lies within maxDistance.
  std::optional<SurfacePoint> closestPoint(const Eigen::Vector3d& query,
                                           double maxDistance = std::numeric_limits<double>::infinity()) const;

  // Whether the point is inside the closed surface: the majority of three ray-parity votes.
  bool contains(const Eigen::Vector3d& point) const;

 private:
  friend class SceneIndex;  // places this BVH in the world as an instance
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The point of triangle abc nearest p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

}  // namespace calvaria
