// Edge topology on meshes whose boundaries, components and defects are known by construction.
#include <gtest/gtest.h>

#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

TEST(MeshTopology, ClosedShapesAreWatertight) {
  for (const TriMesh& mesh : {testing::tetrahedron(), testing::cube(), testing::uvSphere()}) {
    const MeshStatistics stats = meshStatistics(mesh);
    EXPECT_TRUE(stats.watertight);
    EXPECT_EQ(stats.boundaryEdges, 0u);
    EXPECT_EQ(stats.components, 1);
    // Euler characteristic of a sphere: V - E + F = 2.
    const EdgeTopology topology = edgeTopology(mesh);
    EXPECT_EQ(static_cast<long>(mesh.V.rows()) - static_cast<long>(topology.edgeCount) + static_cast<long>(mesh.F.rows()), 2);
  }
}

TEST(MeshTopology, DiscHasOneBoundaryLoopInFaceOrder) {
  const TriMesh disc = testing::openDisc(10.0, 24);
  const auto loops = boundaryLoops(disc);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 24u);
  // Faces run counter-clockwise seen from +z, so the boundary does too: consecutive rim vertices.
  for (std::size_t i = 0; i < loops[0].size(); ++i) EXPECT_EQ(loops[0][(i + 1) % 24], loops[0][i] % 24 + 1);
  const MeshStatistics stats = meshStatistics(disc);
  EXPECT_FALSE(stats.watertight);
  EXPECT_EQ(stats.boundaryEdges, 24u);
}

TEST(MeshTopology, FinHasOneNonManifoldEdge) {
  const EdgeTopology topology = edgeTopology(testing::fin());
  ASSERT_EQ(topology.nonManifoldEdges.size(), 1u);
  EXPECT_EQ(topology.nonManifoldEdges[0], (Edge{0, 1}));
  EXPECT_FALSE(meshStatistics(testing::fin()).watertight);
}

TEST(MeshTopology, BowTieIsOneComponentWithTwoLoops) {
  // The triangles share vertex 0 only: vertex-connected, and each keeps its own boundary loop.
  const TriMesh bowTie = testing::bowTie();
  EXPECT_EQ(connectedComponents(bowTie).count, 1);
  EXPECT_EQ(boundaryLoops(bowTie).size(), 2u);
  EXPECT_TRUE(edgeTopology(bowTie).nonManifoldEdges.empty());
}

TEST(MeshTopology, FlippedFacesAreInconsistentEdges) {
  const MeshStatistics stats = meshStatistics(testing::cubeWithFlippedFaces());
  EXPECT_GT(stats.inconsistentEdges, 0u);
  EXPECT_FALSE(stats.watertight);
}

TEST(MeshTopology, ComponentsAreNumberedLargestFirst) {
  TriMesh both = testing::tetrahedron();
  const TriMesh sphere = testing::uvSphere(5.0, 8, 16, Eigen::Vector3d(50, 0, 0));
  const Eigen::Index faces = both.F.rows();
  appendMesh(both, sphere);
  const Components components = connectedComponents(both);
  ASSERT_EQ(components.count, 2);
  EXPECT_EQ(components.faceCounts[0], static_cast<std::size_t>(sphere.F.rows()));
  EXPECT_EQ(components.faceComponent[0], 1);  // a tetrahedron face: the smaller component
  EXPECT_EQ(components.faceComponent[static_cast<std::size_t>(faces)], 0);
}

}  // namespace
}  // namespace calvaria
