#include "calvaria/planning/mesh/tri_mesh.hpp"

#include <Eigen/Geometry>

namespace calvaria {
namespace {

Eigen::Vector3d corner(const TriMesh& mesh, Eigen::Index f, int c) { return mesh.V.row(mesh.F(f, c)).transpose(); }

// Twice the area vector of face f: its length is twice the area, its direction the normal.
Eigen::Vector3d doubleAreaVector(const TriMesh& mesh, Eigen::Index f) {
  const Eigen::Vector3d a = corner(mesh, f, 0);
  return (corner(mesh, f, 1) - a).cross(corner(mesh, f, 2) - a);
}

}  // namespace

TriMesh meshFromArrays(const std::vector<double>& xyz, const std::vector<int>& faces) {
  TriMesh mesh;
  mesh.V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      xyz.data(), static_cast<Eigen::Index>(xyz.size() / 3), 3);
  mesh.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      faces.data(), static_cast<Eigen::Index>(faces.size() / 3), 3);
  return mesh;
}

void appendMesh(TriMesh& mesh, const TriMesh& other) {
  const Eigen::Index vertices = mesh.V.rows(), faces = mesh.F.rows();
  mesh.V.conservativeResize(vertices + other.V.rows(), 3);
  mesh.V.bottomRows(other.V.rows()) = other.V;
  mesh.F.conservativeResize(faces + other.F.rows(), 3);
  mesh.F.bottomRows(other.F.rows()) = other.F.array() + static_cast<int>(vertices);
}

Eigen::MatrixX3d faceNormals(const TriMesh& mesh) {
  Eigen::MatrixX3d N(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d n = doubleAreaVector(mesh, f);
    const double length = n.norm();
    N.row(f) = length > 0.0 ? Eigen::RowVector3d(n.transpose() / length) : Eigen::RowVector3d::Zero();
  }
  return N;
}

Eigen::MatrixX3d vertexNormals(const TriMesh& mesh) {
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(mesh.V.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::RowVector3d n = doubleAreaVector(mesh, f).transpose();
    for (int c = 0; c < 3; ++c) N.row(mesh.F(f, c)) += n;
  }
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    const double length = N.row(v).norm();
    if (length > 0.0) N.row(v) /= length;
  }
  return N;
}

Eigen::VectorXd faceAreas(const TriMesh& mesh) {
  Eigen::VectorXd A(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) A(f) = 0.5 * doubleAreaVector(mesh, f).norm();
  return A;
}

double surfaceArea(const TriMesh& mesh) { return faceAreas(mesh).sum(); }

double signedVolume(const TriMesh& mesh) {
  // Sum of signed tetrahedra against a point inside the bounding box, which keeps the terms small and
  // the sum accurate for meshes far from the origin (patient coordinates often are).
  const BoundingBox box = boundingBox(mesh);
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  double sixTimesVolume = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = corner(mesh, f, 0) - centre;
    const Eigen::Vector3d b = corner(mesh, f, 1) - centre;
    const Eigen::Vector3d c = corner(mesh, f, 2) - centre;
    sixTimesVolume += a.dot(b.cross(c));
  }
  return sixTimesVolume / 6.0;
}

BoundingBox boundingBox(const TriMesh& mesh) {
  BoundingBox box;
  if (mesh.F.rows() == 0) return box;
  box.min = box.max = corner(mesh, 0, 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d p = corner(mesh, f, c);
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  }
  return box;
}

void transformMesh(TriMesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double s) {
  const Eigen::Matrix3d sR = s * R;
  mesh.V = ((mesh.V * sR.transpose()).rowwise() + t.transpose()).eval();
  if (sR.determinant() < 0.0) mesh.F.col(1).swap(mesh.F.col(2));
}

}  // namespace calvaria
