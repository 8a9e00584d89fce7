// Collapsing the hair-short edges a boolean leaves, so that a solid written as STL's floats stays closed.
#include <gtest/gtest.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/short_edge_collapse.hpp"
#include "synthetic_meshes.hpp"
#include "test_folder.hpp"

namespace calvaria {
namespace {

double shortestEdge(const TriMesh& mesh) {
  double shortest = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) shortest = std::min(shortest, (mesh.V.row(mesh.F(f, k)) - mesh.V.row(mesh.F(f, (k + 1) % 3))).norm());
  return shortest;
}

// A sphere 500 mm from the origin (a skull's coordinates in a scanner's frame) with one vertex moved
// to 1e-6 mm from its neighbour (which lies on a float): as floats the two are one point, and the
// STL read back is not closed. Without the short edge it is, the sphere otherwise unchanged.
TEST(ShortEdgeCollapse, ASolidWithAHairShortEdgeSurvivesStlFloats) {
  TriMesh sphere = testing::uvSphere(10.0, 24, 48);
  sphere.V.rowwise() += Eigen::RowVector3d(500.0, 20.0, 0.0);
  const Eigen::Index moved = sphere.F(100, 0), neighbour = sphere.F(100, 1);
  sphere.V.row(neighbour) = sphere.V.row(neighbour).cast<float>().cast<double>();
  sphere.V.row(moved) = sphere.V.row(neighbour) + Eigen::RowVector3d(1e-6, 0.0, 0.0);
  const std::filesystem::path folder = testing::freshTestFolder("calvaria_short_edges");
  writeMesh(folder / "before.stl", sphere);
  EXPECT_FALSE(isWatertight(readMesh(folder / "before.stl")));  // the fault the collapse is for

  const TriMesh cleaned = withoutShortEdges(sphere);
  EXPECT_EQ(cleaned.V.rows(), sphere.V.rows() - 1);
  EXPECT_EQ(cleaned.F.rows(), sphere.F.rows() - 2);
  EXPECT_GE(shortestEdge(cleaned), kShortestEdgeMm);
  EXPECT_TRUE(isWatertight(cleaned));
  EXPECT_NEAR(signedVolume(cleaned), signedVolume(sphere), 1e-6 * signedVolume(sphere));
  writeMesh(folder / "after.stl", cleaned);
  EXPECT_TRUE(isWatertight(readMesh(folder / "after.stl")));
  std::filesystem::remove_all(folder);
}

TEST(ShortEdgeCollapse, AMeshWithoutShortEdgesIsLeftAsItIs) {
  const TriMesh sphere = testing::uvSphere(10.0, 24, 48);
  const TriMesh same = withoutShortEdges(sphere);
  ASSERT_EQ(same.V.rows(), sphere.V.rows());
  EXPECT_EQ(same.F, sphere.F);
  EXPECT_EQ(same.V, sphere.V);
}

TEST(ShortEdgeCollapse, AnOpenMeshIsRefused) { EXPECT_THROW(withoutShortEdges(testing::openDisc()), Error); }

}  // namespace
}  // namespace calvaria
