// Corefinement booleans on solids whose results are known exactly.
#include <gtest/gtest.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/mesh_boolean.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

TriMesh shiftedCube(double edge, const Eigen::Vector3d& offset) {
  TriMesh cube = testing::cube(edge);
  transformMesh(cube, Eigen::Matrix3d::Identity(), offset);
  return cube;
}

TEST(MeshBoolean, OverlappingCubesGiveExactVolumes) {
  // Two 10 mm cubes overlapping in a 5 x 5 x 5 mm corner: difference 875 mm³, intersection 125 mm³.
  const TriMesh a = testing::cube(10.0);
  const TriMesh b = shiftedCube(10.0, Eigen::Vector3d(5, 5, 5));
  const TriMesh difference = meshDifference(a, b);
  const TriMesh intersection = meshIntersection(a, b);
  EXPECT_TRUE(meshStatistics(difference).watertight);
  EXPECT_TRUE(meshStatistics(intersection).watertight);
  EXPECT_NEAR(signedVolume(difference), 875.0, 1e-9);
  EXPECT_NEAR(signedVolume(intersection), 125.0, 1e-9);
}

TEST(MeshBoolean, DisjointSolidsGiveAnEmptyIntersection) {
  const TriMesh far = shiftedCube(10.0, Eigen::Vector3d(50, 0, 0));
  EXPECT_EQ(meshIntersection(testing::cube(10.0), far).F.rows(), 0);
  EXPECT_NEAR(signedVolume(meshDifference(testing::cube(10.0), far)), 1000.0, 1e-9);
}

TEST(MeshBoolean, OpenInputIsRefused) {
  EXPECT_THROW(meshDifference(testing::openDisc(), testing::cube()), Error);
}

}  // namespace
}  // namespace calvaria
