// Welding, degenerate-face removal and orientation repair.
#include <gtest/gtest.h>

#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

TEST(MeshRepair, ExactWeldTurnsASoupBackIntoTheCube) {
  const WeldResult weld = weldVertices(testing::triangleSoup(testing::cube()), 0.0);
  EXPECT_EQ(weld.mesh.V.rows(), 8);
  EXPECT_EQ(weld.mergedVertices, 36u - 8u);
  EXPECT_TRUE(meshStatistics(weld.mesh).watertight);
}

TEST(MeshRepair, ToleranceWeldMergesOnlyWithinTolerance) {
  TriMesh soup = testing::triangleSoup(testing::cube());
  // Jitter every corner by at most 0.002 mm per axis: a 0.01 mm weld closes the cube, an exact weld does not.
  for (Eigen::Index v = 0; v < soup.V.rows(); ++v) soup.V.row(v).array() += 0.002 * double((v % 3) - 1);
  EXPECT_FALSE(meshStatistics(weldVertices(soup, 0.0).mesh).watertight);
  const WeldResult welded = weldVertices(soup, 0.01);
  EXPECT_EQ(welded.mesh.V.rows(), 8);
  EXPECT_TRUE(meshStatistics(welded.mesh).watertight);
  // Every vertex is within the tolerance of its representative.
  for (Eigen::Index v = 0; v < soup.V.rows(); ++v)
    EXPECT_LE((soup.V.row(v) - welded.mesh.V.row(welded.vertexMap[static_cast<std::size_t>(v)])).norm(), 0.01);
}

TEST(MeshRepair, WeldingCollapsesTinyFaces) {
  TriMesh mesh = testing::tetrahedron(10.0);
  mesh.V.row(3) << 0.001, 0.0, 0.0;  // within 0.01 mm of vertex 0
  const WeldResult weld = weldVertices(mesh, 0.01);
  EXPECT_EQ(weld.collapsedFaces, 2u);  // the two faces that used both vertex 0 and vertex 3
  EXPECT_EQ(weld.mesh.F.rows(), 2);
  EXPECT_EQ(weldVertices(mesh, 0.01, /*keepCollapsedFaces=*/true).mesh.F.rows(), 4);
}

TEST(MeshRepair, DegenerateSliversAreFoundAndRemoved) {
  TriMesh mesh = testing::cubeWithDegenerateSlivers();
  const std::vector<int> degenerate = degenerateFaces(mesh);
  EXPECT_EQ(degenerate, (std::vector<int>{12, 13}));
  removeFaces(mesh, degenerate);
  EXPECT_EQ(removeUnusedVertices(mesh), 1u);  // the vertex that only the collinear sliver used
  EXPECT_TRUE(meshStatistics(mesh).watertight);
  EXPECT_NEAR(signedVolume(mesh), 1000.0, 1e-9);
}

TEST(MeshRepair, OrientationIsMadeConsistentAndOutward) {
  TriMesh mesh = testing::cubeWithFlippedFaces();
  const OrientResult result = orientConsistently(mesh);
  EXPECT_TRUE(result.orientable);
  EXPECT_EQ(result.flippedFaces, 3u);
  EXPECT_TRUE(meshStatistics(mesh).watertight);
  EXPECT_NEAR(signedVolume(mesh), 1000.0, 1e-9);

  // An inside-out sphere is turned the right way round.
  TriMesh inverted = testing::uvSphere(10.0, 16, 32);
  inverted.F.col(1).swap(inverted.F.col(2));
  EXPECT_LT(signedVolume(inverted), 0.0);
  EXPECT_EQ(orientConsistently(inverted).flippedFaces, static_cast<std::size_t>(inverted.F.rows()));
  EXPECT_GT(signedVolume(inverted), 0.0);
}

TEST(MeshRepair, OpenMeshesAreMadeConsistentWithoutAVolumeFlip) {
  TriMesh disc = testing::openDisc();
  disc.F.row(3) = Eigen::RowVector3i(disc.F(3, 0), disc.F(3, 2), disc.F(3, 1));
  EXPECT_EQ(orientConsistently(disc).flippedFaces, 1u);
  EXPECT_EQ(edgeTopology(disc).inconsistentEdges, 0u);
}

}  // namespace
}  // namespace calvaria
