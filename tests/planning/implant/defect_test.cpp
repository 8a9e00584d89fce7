// Defects through the full thickness of a shell, checked against analytic volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/defect_tool.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

// Volume of the part of a spherical shell (radii R > r, centred at 0) inside a cylinder of radius a
// through the centre: 2π/3 [(R³ - (R² - a²)^1.5) - (r³ - (r² - a²)^1.5)], one side only.
double shellCapVolume(double R, double r, double a) {
  const auto cap = [a](double s) { return s * s * s - std::pow(s * s - a * a, 1.5); };
  return 2.0 * std::numbers::pi / 3.0 * (cap(R) - cap(r));
}

TEST(Defect, CylinderRemovesTheFullThicknessOfAShell) {
  // An 80 mm shell with 7 mm of bone; a 20 mm cylindrical defect centred on the outer surface.
  // The sphere is faceted (192 segments), which costs about 0.1 % of volume: 1 % tolerance on the
  // piece, 0.1 % on the sum, which only the boolean's own rounding can break.
  const TriMesh shell = testing::sphericalShell(80.0, 73.0);
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(80.0, 0.0, 0.0);
  spec.radius = 20.0;
  const DefectResult result = makeDefect(shell, spec);
  EXPECT_TRUE(meshStatistics(result.defective).watertight);
  EXPECT_TRUE(meshStatistics(result.piece).watertight);
  EXPECT_GT(std::abs(result.axis.x()), 0.999);  // the surface normal at (80, 0, 0)
  const double expected = shellCapVolume(80.0, 73.0, 20.0);
  EXPECT_NEAR(result.removedVolume, expected, 0.01 * expected);
  EXPECT_NEAR(signedVolume(result.defective) + result.removedVolume, signedVolume(shell), 1e-3 * signedVolume(shell));
  // Through the full thickness: the piece reaches both the inner and the outer surface.
  const BoundingBox box = boundingBox(result.piece);
  EXPECT_LT(box.min.x(), 73.0 * std::cos(std::asin(20.0 / 73.0)) + 0.5);
  EXPECT_GT(box.max.x(), 79.5);
}

TEST(Defect, SphereDefectKeepsTheShellClosed) {
  const TriMesh shell = testing::sphericalShell(80.0, 73.0);
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(0.0, 0.0, 80.0);
  spec.radius = 15.0;
  spec.shape = DefectShape::Sphere;
  const DefectResult result = makeDefect(shell, spec);
  EXPECT_TRUE(meshStatistics(result.defective).watertight);
  EXPECT_NEAR(signedVolume(result.defective) + result.removedVolume, signedVolume(shell), 1e-3 * signedVolume(shell));
}

TEST(Defect, BevelledOvalRaggedCutRemovesTheBoneOfItsToolAndBadShapesAreRefused) {
  const TriMesh shell = testing::sphericalShell(80.0, 73.0);
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(80.0, 0.0, 0.0);
  spec.radius = 18.0;
  spec.bevelDegrees = 30.0;
  spec.aspect = 1.8;
  spec.raggedness = 1.5;
  const DefectResult result = makeDefect(shell, spec);
  EXPECT_TRUE(meshStatistics(result.defective).watertight);
  EXPECT_TRUE(meshStatistics(result.piece).watertight);
  EXPECT_NEAR(signedVolume(result.defective) + result.removedVolume, signedVolume(shell), 1e-3 * signedVolume(shell));
  // Wider at the outer table than at the inner: the piece reaches farther from the axis outside.
  const DefectTool tool(spec, result.axis);
  EXPECT_GT(tool.radiusAt(0.0, 0.0), tool.radiusAt(0.0, -7.0) + 7.0 * std::tan(30.0 * std::numbers::pi / 180.0) - 2.0 * spec.raggedness);
  // A bevel on a ball, a squashed or inside-out outline, a negative raggedness: each refused.
  std::vector<DefectSpec> wrong(4, spec);
  wrong[0].shape = DefectShape::Sphere;
  wrong[1].aspect = 0.5;
  wrong[2].raggedness = -1.0;
  wrong[3].irregularity = 0.9;
  for (const DefectSpec& bad : wrong) EXPECT_THROW(makeDefect(shell, bad), Error);
}

TEST(Defect, DefectAwayFromTheBoneIsAnError) {
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(300.0, 0.0, 0.0);
  spec.radius = 20.0;
  try {
    makeDefect(testing::sphericalShell(80.0, 73.0, 32, 64), spec);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not cut the skull"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace calvaria
