#pragma once
// A triangle mesh in the libigl style, and the measurements every tool needs of it.
//
//   V  #V by 3 vertex positions, millimetres, patient LPS
//   F  #F by 3 vertex indices per triangle, counter-clockwise seen from outside

#include <Eigen/Core>
#include <vector>

namespace calvaria {

struct TriMesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;

  Eigen::Index vertexCount() const { return V.rows(); }
  Eigen::Index faceCount() const { return F.rows(); }
  bool empty() const { return F.rows() == 0; }
};

struct BoundingBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d size() const { return max - min; }
};

// A mesh from flat arrays as readers and extractors collect them: x, y, z per vertex and three indices
// per face.
TriMesh meshFromArrays(const std::vector<double>& xyz, const std::vector<int>& faces);

// Adds `other`'s vertices and faces to `mesh` (as separate components).
void appendMesh(TriMesh& mesh, const TriMesh& other);

// Unit normal of each face (#F by 3); zero for degenerate faces.
Eigen::MatrixX3d faceNormals(const TriMesh& mesh);

// Area-weighted unit normal of each vertex (#V by 3); zero for vertices used by no face.
Eigen::MatrixX3d vertexNormals(const TriMesh& mesh);

// Centroid of face f, mm.
inline Eigen::Vector3d faceCentroid(const TriMesh& mesh, Eigen::Index f) {
  return (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))).transpose() / 3.0;
}

// Area of each face (#F), mm².
Eigen::VectorXd faceAreas(const TriMesh& mesh);

// Total surface area, mm².
double surfaceArea(const TriMesh& mesh);

// Signed enclosed volume, mm³ (divergence theorem): positive for a closed mesh whose faces point outward.
double signedVolume(const TriMesh& mesh);

// Axis-aligned bounding box of the vertices that faces use; zero box for an empty mesh.
BoundingBox boundingBox(const TriMesh& mesh);

// Applies x' = s * R x + t to every vertex. A reflection (det R < 0) also flips every face so that
// normals keep pointing outward.
void transformMesh(TriMesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double s = 1.0);

}  // namespace calvaria
