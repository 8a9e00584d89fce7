// Measurements of TriMesh against shapes whose figures are known exactly or analytically.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

TEST(TriMesh, CubeAreaAndVolumeAreExact) {
  const TriMesh cube = testing::cube(10.0);
  EXPECT_NEAR(surfaceArea(cube), 600.0, 1e-9);   // 6 faces of 100 mm²
  EXPECT_NEAR(signedVolume(cube), 1000.0, 1e-9);  // mm³, positive: faces point outward
}

TEST(TriMesh, VolumeIsAccurateFarFromTheOrigin) {
  // Patient coordinates are often hundreds of mm from the origin; 1e-6 mm³ would be lost otherwise.
  TriMesh cube = testing::cube(10.0);
  transformMesh(cube, Eigen::Matrix3d::Identity(), Eigen::Vector3d(5e4, -3e4, 8e4));
  EXPECT_NEAR(signedVolume(cube), 1000.0, 1e-6);
}

TEST(TriMesh, SphereConvergesToAnalyticFigures) {
  // A UV sphere with 128 x 256 steps is within 0.1 % of 4πr² and 4/3πr³.
  const double r = 20.0;
  const TriMesh sphere = testing::uvSphere(r, 128, 256);
  EXPECT_NEAR(surfaceArea(sphere), 4.0 * std::numbers::pi * r * r, 1e-3 * 4.0 * std::numbers::pi * r * r);
  EXPECT_NEAR(signedVolume(sphere), 4.0 / 3.0 * std::numbers::pi * r * r * r, 1e-3 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
}

TEST(TriMesh, FaceNormalsPointOutOfTheCube) {
  const TriMesh cube = testing::cube(10.0);
  const Eigen::MatrixX3d N = faceNormals(cube);
  for (Eigen::Index f = 0; f < cube.F.rows(); ++f) {
    const Eigen::Vector3d centre = (cube.V.row(cube.F(f, 0)) + cube.V.row(cube.F(f, 1)) + cube.V.row(cube.F(f, 2))) / 3.0;
    EXPECT_GT(N.row(f).dot(centre - Eigen::Vector3d(5, 5, 5)), 0.0) << "face " << f;
    EXPECT_NEAR(N.row(f).norm(), 1.0, 1e-12);
  }
}

TEST(TriMesh, VertexNormalsOfASpherePointRadially) {
  const TriMesh sphere = testing::uvSphere(10.0, 32, 64);
  const Eigen::MatrixX3d N = vertexNormals(sphere);
  for (Eigen::Index v = 0; v < sphere.V.rows(); ++v)
    EXPECT_GT(N.row(v).dot(sphere.V.row(v).normalized()), 0.99) << "vertex " << v;  // within about 8°
}

TEST(TriMesh, BoundingBoxOfTheCube) {
  const BoundingBox box = boundingBox(testing::cube(10.0));
  EXPECT_EQ(box.min, Eigen::Vector3d::Zero());
  EXPECT_EQ(box.max, Eigen::Vector3d(10, 10, 10));
}

TEST(TriMesh, MirroringKeepsNormalsOutward) {
  TriMesh cube = testing::cube(10.0);
  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  transformMesh(cube, mirror, Eigen::Vector3d::Zero(), 2.0);
  EXPECT_NEAR(signedVolume(cube), 8000.0, 1e-9);  // scaled by 2: 20³ mm³, still positive
  EXPECT_NEAR(boundingBox(cube).min.x(), -20.0, 1e-12);
}

}  // namespace
}  // namespace calvaria
