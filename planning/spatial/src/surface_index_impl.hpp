#pragma once
// What SurfaceIndex keeps behind its interface: the mesh and its Embree BVH. Shared with SceneIndex,
// which places these BVHs in the world as instances.

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <limits>

#include "calvaria/planning/spatial/surface_index.hpp"
#include "embree_device.hpp"

namespace calvaria {

struct SurfaceIndex::Impl {
  TriMesh mesh;
  Eigen::Vector3d offset;  // Embree works in floats: coordinates are stored relative to the mesh centre
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }

  Eigen::Vector3d faceNormal(unsigned face) const {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(face, 0)), b = mesh.V.row(mesh.F(face, 1)), c = mesh.V.row(mesh.F(face, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }

  RTCRayHit makeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit, double tnear, double tfar) const {
    RTCRayHit ray{};
    const Eigen::Vector3d o = origin - offset;
    ray.ray.org_x = static_cast<float>(o.x());
    ray.ray.org_y = static_cast<float>(o.y());
    ray.ray.org_z = static_cast<float>(o.z());
    ray.ray.dir_x = static_cast<float>(unit.x());
    ray.ray.dir_y = static_cast<float>(unit.y());
    ray.ray.dir_z = static_cast<float>(unit.z());
    ray.ray.tnear = static_cast<float>(tnear);
    ray.ray.tfar = std::isfinite(tfar) ? static_cast<float>(tfar) : std::numeric_limits<float>::infinity();
    ray.ray.mask = 0xFFFFFFFFu;
    ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    ray.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return ray;
  }

  SurfaceHit makeHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit, float t, unsigned face) const {
    SurfaceHit hit;
    hit.distance = t;
    hit.face = face;
    hit.point = origin + static_cast<double>(t) * unit;
    hit.normal = faceNormal(face);
    return hit;
  }
};

}  // namespace calvaria
