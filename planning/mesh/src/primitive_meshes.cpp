#include "calvaria/planning/mesh/primitive_meshes.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

namespace calvaria {

TriMesh sphereMesh(const Eigen::Vector3d& centre, double radius, int rings, int segments) {
  std::vector<double> xyz;
  std::vector<int> faces;
  for (int r = 1; r < rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / segments;
      const Eigen::Vector3d p =
          centre + radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    }
  }
  const int north = (rings - 1) * segments, south = north + 1;
  xyz.insert(xyz.end(), {centre.x(), centre.y(), centre.z() + radius, centre.x(), centre.y(), centre.z() - radius});
  const auto at = [&](int r, int s) { return (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    faces.insert(faces.end(), {north, at(1, s), at(1, s + 1)});
    faces.insert(faces.end(), {south, at(rings - 1, s + 1), at(rings - 1, s)});
    for (int r = 1; r + 1 < rings; ++r) {
      faces.insert(faces.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      faces.insert(faces.end(), {at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
  }
  return meshFromArrays(xyz, faces);
}

TriMesh cylinderMesh(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double halfLength,
                     int segments) {
  const Eigen::Vector3d w = axis.normalized();
  const Eigen::Vector3d u = w.unitOrthogonal();
  const Eigen::Vector3d v = w.cross(u);
  std::vector<double> xyz;
  std::vector<int> faces;
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector3d base = centre + (end == 0 ? -halfLength : halfLength) * w;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / segments;
      const Eigen::Vector3d p = base + radius * (std::cos(phi) * u + std::sin(phi) * v);
      xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    }
  }
  const int bottomCentre = 2 * segments, topCentre = bottomCentre + 1;
  for (const double side : {-halfLength, halfLength}) {
    const Eigen::Vector3d p = centre + side * w;
    xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  }
  for (int s = 0; s < segments; ++s) {
    const int a = s, b = (s + 1) % segments, c = segments + s, d = segments + (s + 1) % segments;
    faces.insert(faces.end(), {a, b, d, a, d, c});          // side, counter-clockwise seen from outside
    faces.insert(faces.end(), {bottomCentre, b, a});        // bottom cap faces -w
    faces.insert(faces.end(), {topCentre, c, d});           // top cap faces +w
  }
  return meshFromArrays(xyz, faces);
}

}  // namespace calvaria
