#pragma once
// The one spatial index over everything a plan shows: the skull, bone segments, templates, implants
// and markers, each placed in the world by its own rigid pose. Tools pick through it (mouse rays on
// the desktop, controller rays in the headset) and planning asks it for the nearest surface.
//
// Each mesh keeps its own BVH (a SurfaceIndex) and enters the world as an Embree instance, so moving
// a bone segment changes one transform and rebuilds only the small top level, never the mesh's BVH.
// Objects that share a SurfaceIndex share its BVH.
//
// Queries may run from any number of threads at once; a change waits until the queries running end.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

// Which kinds of object a query sees: a ray that places a marker meets the bone and passes through
// the see-through template; a ray that selects a marker sees markers only.
using LayerMask = std::uint32_t;
namespace layer {
inline constexpr LayerMask kBone = 1u << 0;      // the skull and its bone segments
inline constexpr LayerMask kTemplate = 1u << 1;  // template surfaces: a mirrored skull, a fitted sphere
inline constexpr LayerMask kProduct = 1u << 2;   // implants, plates, cutting templates
inline constexpr LayerMask kMarker = 1u << 3;    // markers and tool handles
inline constexpr LayerMask kAll = ~0u;
}  // namespace layer

using ObjectId = std::uint64_t;

struct PickResult {
  ObjectId object = 0;
  Eigen::Index element = -1;  // the triangle hit, or the sphere's index among its object's spheres
  Eigen::Vector3d barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);  // weights of the triangle's corners
  Eigen::Vector3d position = Eigen::Vector3d::Zero();              // world, mm
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();                // world, unit: the face's, or the sphere's
  double distance = 0.0;                                           // along the ray, mm
};

struct ClosestSurfacePoint {
  ObjectId object = 0;
  Eigen::Index face = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, mm
  double distance = 0.0;                               // from the query, mm
};

// A pickable ball (a marker, a handle), in world coordinates.
struct PickSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;
};

class SceneIndex {
 public:
  SceneIndex();
  ~SceneIndex();
  SceneIndex(const SceneIndex&) = delete;
  SceneIndex& operator=(const SceneIndex&) = delete;

  // Adds an object, or replaces the one with this id: a mesh in its own coordinates, put in the
  // world by `pose`.
  void addMesh(ObjectId id, std::shared_ptr<const SurfaceIndex> surface, LayerMask layers,
               const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  // Adds or replaces an object made of balls (all the markers of one kind, say).
  void addSpheres(ObjectId id, const std::vector<PickSphere>& spheres, LayerMask layers);
  // Moves a mesh object: its instance transform changes, its BVH stays.
  void setPose(ObjectId id, const Eigen::Isometry3d& pose);
  void remove(ObjectId id);

  bool contains(ObjectId id) const;

  // The nearest hit of the ray origin + t·direction, 0 <= t <= maxDistance, among the objects on
  // `layers`. `direction` need not be unit length; distances are in mm.
  std::optional<PickResult> pick(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, LayerMask layers = layer::kAll,
                                 double maxDistance = std::numeric_limits<double>::infinity()) const;

  // The nearest point on the mesh objects on `layers`; nullopt when none lies within maxDistance.
  std::optional<ClosestSurfacePoint> closestPoint(const Eigen::Vector3d& point, LayerMask layers = layer::kAll,
                                                  double maxDistance = std::numeric_limits<double>::infinity()) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace calvaria
