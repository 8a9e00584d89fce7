// Simplification keeps the surface: closed, the same volume, the same shape, far fewer triangles.
#include <gtest/gtest.h>

#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/mesh_simplify.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

TEST(MeshSimplify, SphereStaysASphere) {
  // 32,640 triangles of a 20 mm sphere down to 3,000: every vertex stays on the sphere within 0.05 mm
  // (edge collapse places vertices by quadric error, which for a sphere means on its surface) and the
  // volume within 0.5 % (a 3,000-triangle polyhedron loses about 0.3 % to faceting).
  const double r = 20.0;
  const TriMesh sphere = testing::uvSphere(r, 128, 128);
  const TriMesh simple = simplifyMesh(sphere, 3000);
  EXPECT_LE(simple.F.rows(), 3000);
  EXPECT_GE(simple.F.rows(), 2990);
  EXPECT_TRUE(meshStatistics(simple).watertight);
  for (Eigen::Index v = 0; v < simple.V.rows(); ++v) EXPECT_NEAR(simple.V.row(v).norm(), r, 0.05);
  const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(signedVolume(simple), volume, 0.005 * volume);
}

TEST(MeshSimplify, SmallEnoughMeshIsReturnedUnchanged) {
  const TriMesh cube = testing::cube();
  EXPECT_EQ(simplifyMesh(cube, 100).F, cube.F);
}

TEST(MeshSimplify, OpenMeshIsRefused) { EXPECT_THROW(simplifyMesh(testing::openDisc(10.0, 64), 10), Error); }

}  // namespace
}  // namespace calvaria
