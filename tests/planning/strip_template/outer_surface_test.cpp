// Outer-surface growing (the template paper's figure 2a) on the cap a plane cuts off a spherical
// shell of radii 50 and 44 mm at z = 30 mm: the outer table alone is kept (every vertex 50 mm from
// the centre, the cap's area 2πRh), a seed on the inner table keeps the inner table alone, the
// threshold decides how far the growing goes, and bad options are refused. Tolerances in mm.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/shell_thickening.hpp"
#include "calvaria/planning/strip_template/outer_surface.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

const TriMesh& shellCap() {
  static const TriMesh cap = [] {
    const std::array<Plane, 1> plane{Plane{Eigen::Vector3d(0.0, 0.0, 30.0), Eigen::Vector3d::UnitZ()}};
    const BoneCut cut = cutBone(testing::sphericalShell(50.0, 44.0), plane);
    for (const TriMesh& segment : cut.segments)
      if (segment.V.col(2).minCoeff() > 29.0) return segment;
    return TriMesh{};
  }();
  return cap;
}

TEST(OuterSurface, GrowingKeepsOnlyTheOuterTableOfAShellSegment) {
  const TriMesh& cap = shellCap();
  ASSERT_FALSE(cap.empty());
  const OuterSurface outer = growOuterSurface(cap, Eigen::Vector3d::Zero());
  // The seed faces away from the centre, on the outer table.
  EXPECT_NEAR(faceCentroid(cap, outer.seedFace).norm(), 50.0, 0.05);
  const Eigen::VectorXd radii = outer.surface.V.rowwise().norm();
  EXPECT_NEAR(radii.maxCoeff(), 50.0, 1e-6);
  EXPECT_GT(radii.minCoeff(), 49.99);  // the rim's cut points lie on chords, 7 µm inside the sphere
  const double capArea = 2.0 * EIGEN_PI * 50.0 * (50.0 - 30.0);
  EXPECT_NEAR(outer.area, capArea, 0.01 * capArea);
  EXPECT_LT(outer.faces.size(), static_cast<std::size_t>(cap.F.rows()));
  EXPECT_EQ(outer.surface.F.rows(), static_cast<Eigen::Index>(outer.faces.size()));
}

TEST(OuterSurface, ASeedOnTheInnerTableKeepsTheInnerTable) {
  const TriMesh& cap = shellCap();
  int inner = 0;
  for (int f = 0; f < static_cast<int>(cap.F.rows()); ++f)
    if (faceCentroid(cap, f).norm() < faceCentroid(cap, inner).norm()) inner = f;
  OuterSurfaceOptions options;
  options.seedFace = inner;
  const OuterSurface grown = growOuterSurface(cap, Eigen::Vector3d::Zero(), options);
  const Eigen::VectorXd radii = grown.surface.V.rowwise().norm();
  EXPECT_NEAR(radii.minCoeff(), 44.0, 0.01);
  EXPECT_LT(radii.maxCoeff(), 44.0 + 1e-6);
}

TEST(OuterSurface, TheThresholdDecidesHowFarTheGrowingGoes) {
  const TriMesh& cap = shellCap();
  const std::size_t atDefault = growOuterSurface(cap, Eigen::Vector3d::Zero()).faces.size();
  OuterSurfaceOptions options;
  options.thresholdDegrees = 179.0;  // every edge is crossed: the whole closed segment
  EXPECT_EQ(growOuterSurface(cap, Eigen::Vector3d::Zero(), options).faces.size(), static_cast<std::size_t>(cap.F.rows()));
  options.thresholdDegrees = 0.5;  // below the 1.9° between neighbouring faces of the sphere
  EXPECT_LT(growOuterSurface(cap, Eigen::Vector3d::Zero(), options).faces.size(), atDefault / 10);
}

TEST(OuterSurface, BadOptionsAreRefused) {
  const TriMesh& cap = shellCap();
  for (const double threshold : {0.0, 180.0, -5.0, std::numeric_limits<double>::quiet_NaN()}) {
    OuterSurfaceOptions options;
    options.thresholdDegrees = threshold;
    EXPECT_THROW(growOuterSurface(cap, Eigen::Vector3d::Zero(), options), Error) << threshold;
  }
  for (const int seed : {-1, static_cast<int>(cap.F.rows())}) {
    OuterSurfaceOptions options;
    options.seedFace = seed;
    EXPECT_THROW(growOuterSurface(cap, Eigen::Vector3d::Zero(), options), Error) << seed;
  }
  EXPECT_THROW(growOuterSurface(TriMesh{}, Eigen::Vector3d::Zero()), Error);
}

// The reverse: the grown outer table given 1 mm inward is a closed, consistently oriented solid
// between radii 50 and 49 mm, its volume the shell's 2π(R³ − r³)(1 − cos θ)/3 within 1 %.
TEST(OuterSurface, TheOuterTableThickenedInwardIsAClosedShell) {
  const OuterSurface outer = growOuterSurface(shellCap(), Eigen::Vector3d::Zero());
  const TriMesh solid = thickenInward(outer.surface, kShellThicknessMm);
  const MeshStatistics stats = meshStatistics(solid);
  EXPECT_TRUE(stats.watertight);
  EXPECT_EQ(stats.inconsistentEdges, 0u);
  EXPECT_EQ(stats.components, 1);
  const Eigen::VectorXd radii = solid.V.rowwise().norm();
  EXPECT_NEAR(radii.minCoeff(), 49.0, 0.01);
  const double oneMinusCos = 1.0 - 30.0 / 50.0;  // the cap's half angle, cut at z = 30
  const double shell = 2.0 * EIGEN_PI * (std::pow(50.0, 3) - std::pow(49.0, 3)) * oneMinusCos / 3.0;
  EXPECT_NEAR(stats.volume, shell, 0.01 * shell);
  EXPECT_THROW(thickenInward(outer.surface, 0.0), Error);
  EXPECT_THROW(thickenInward(testing::sphericalShell(50.0, 44.0, 12, 24)), Error);  // closed: no border
}

}  // namespace
}  // namespace calvaria
