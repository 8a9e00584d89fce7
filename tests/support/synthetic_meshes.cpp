#include "synthetic_meshes.hpp"

#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"

#include <cmath>
#include <cstring>
#include <numbers>

namespace calvaria::testing {

TriMesh tetrahedron(double a) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, a, 0, 0, 0, a, 0, 0, 0, a;
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

TriMesh cube(double e) {
  TriMesh m;
  m.V.resize(8, 3);
  m.V << 0, 0, 0, e, 0, 0, e, e, 0, 0, e, 0, 0, 0, e, e, 0, e, e, e, e, 0, e, e;
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7;
  return m;
}

TriMesh uvSphere(double radius, int rings, int segments, const Eigen::Vector3d& centre) {
  return sphereMesh(centre, radius, rings, segments);
}

TriMesh cylinderPatch(double radius, double halfAngle, double height) {
  const int around = static_cast<int>(std::lround(2.0 * halfAngle * 180.0 / EIGEN_PI)), up = static_cast<int>(std::lround(height));
  TriMesh mesh;
  mesh.V.resize((around + 1) * (up + 1), 3);
  for (int i = 0; i <= around; ++i)
    for (int j = 0; j <= up; ++j) {
      const double theta = -halfAngle + 2.0 * halfAngle * i / around;
      mesh.V.row(i * (up + 1) + j) << radius * std::cos(theta), radius * std::sin(theta), height * j / up;
    }
  mesh.F.resize(2 * around * up, 3);
  int f = 0;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < up; ++j) {
      const int a = i * (up + 1) + j, b = (i + 1) * (up + 1) + j;
      mesh.F.row(f++) << a, b, b + 1;  // θ then z: (θ̂ × ẑ) is outward
      mesh.F.row(f++) << a, b + 1, a + 1;
    }
  return mesh;
}

TriMesh sphericalShell(double outerRadius, double innerRadius, int rings, int segments) {
  TriMesh shell = uvSphere(outerRadius, rings, segments);
  TriMesh inner = uvSphere(innerRadius, rings, segments);
  inner.F.col(1).swap(inner.F.col(2));
  appendMesh(shell, inner);
  return shell;
}

TriMesh openDisc(double radius, int segments) {
  TriMesh m;
  m.V.resize(segments + 1, 3);
  m.V.row(0).setZero();
  for (int s = 0; s < segments; ++s) {
    const double phi = 2.0 * std::numbers::pi * s / segments;
    m.V.row(s + 1) << radius * std::cos(phi), radius * std::sin(phi), 0.0;
  }
  m.F.resize(segments, 3);
  for (int s = 0; s < segments; ++s) m.F.row(s) << 0, s + 1, (s + 1) % segments + 1;
  return m;
}

TriMesh bowTie() {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 10, -5, 0, 10, 5, 0, -10, 5, 0, -10, -5, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 3, 4;
  return m;
}

TriMesh fin() {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 0, 0, 10, 10, 0, 0, -10, 0, 0, 0, 10, 0;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  return m;
}

TriMesh cubeWithFlippedFaces() {
  TriMesh m = cube();
  for (int f : {0, 5, 9}) m.F.row(f) = Eigen::RowVector3i(m.F(f, 0), m.F(f, 2), m.F(f, 1));
  return m;
}

TriMesh cubeWithDegenerateSlivers() {
  TriMesh m = cube();
  m.V.conservativeResize(9, 3);
  m.V.row(8) << 5, 0, 0;  // on the edge from vertex 0 to vertex 1
  m.F.conservativeResize(14, 3);
  m.F.row(12) << 0, 0, 1;  // repeated index
  m.F.row(13) << 0, 8, 1;  // collinear corners
  return m;
}

TriMesh triangleSoup(const TriMesh& mesh) {
  TriMesh soup;
  soup.V.resize(mesh.F.rows() * 3, 3);
  soup.F.resize(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      soup.V.row(3 * f + c) = mesh.V.row(mesh.F(f, c));
      soup.F(f, c) = static_cast<int>(3 * f + c);
    }
  return soup;
}

Volume ballVolume(double radius, const Eigen::Vector3d& spacing, const std::array<int, 3>& size,
                  const Eigen::Vector3d& centre) {
  Volume v;
  v.size = size;
  v.spacing = spacing;
  v.type = ScalarType::Float32;
  v.data.resize(v.voxelCount() * sizeof(float));
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i) {
        const float inside = static_cast<float>(radius - (v.position(Eigen::Vector3d(i, j, k)) - centre).norm());
        std::memcpy(v.data.data() + v.index(i, j, k) * sizeof(float), &inside, sizeof(float));
      }
  return v;
}

TriMesh eggSkull() {
  auto egg = [](double shrink) {
    TriMesh mesh = uvSphere(1.0, 96, 192);
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
      const double x = mesh.V(v, 0), y = mesh.V(v, 1), z = mesh.V(v, 2);
      mesh.V.row(v) << (70.0 - shrink) * x, ((y > 0 ? 95.0 : 85.0) - shrink) * y, ((z > 0 ? 75.0 : 60.0) - shrink) * z;
    }
    return mesh;
  };
  TriMesh skull = egg(0.0);
  TriMesh inner = egg(7.0);
  inner.F.col(1).swap(inner.F.col(2));
  appendMesh(skull, inner);
  return skull;
}

CutSphere sphereWithDefect(double radius, double a, double b, const Eigen::Vector3d& towards, const Eigen::Isometry3d& pose) {
  TriMesh sphere = sphereMesh(Eigen::Vector3d::Zero(), radius, 180, 360);
  const Eigen::Vector3d axis = towards.normalized(), across = axis.unitOrthogonal(), other = axis.cross(across);
  std::vector<bool> inDefect(std::size_t(sphere.F.rows()));
  for (Eigen::Index f = 0; f < sphere.F.rows(); ++f) {
    const Eigen::Vector3d c = faceCentroid(sphere, f).normalized();
    if (c.dot(axis) <= 0.0) continue;
    const double x = radius * std::atan2(c.dot(across), c.dot(axis)), y = radius * std::atan2(c.dot(other), c.dot(axis));
    inDefect[std::size_t(f)] = (x * x) / (a * a) + (y * y) / (b * b) < 1.0;
  }
  std::vector<bool> bone(inDefect.size());
  for (std::size_t f = 0; f < bone.size(); ++f) bone[f] = !inDefect[f];
  CutSphere cut{keptFaces(sphere, bone), keptFaces(sphere, inDefect)};
  for (TriMesh* mesh : {&cut.skull, &cut.cap}) transformMesh(*mesh, pose.linear(), pose.translation());
  return cut;
}

}  // namespace calvaria::testing
