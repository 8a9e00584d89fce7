// Plane sections: the curves lie on the plane and on the mesh, close on closed meshes, and measure
// what geometry says (a great circle's length, a square's perimeter). Tolerances in mm.
#include <gtest/gtest.h>

#include <numbers>

#include "calvaria/planning/cutting/plane_section.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

TEST(PlaneSection, ASphereCutThroughItsCentreGivesOneClosedGreatCircle) {
  const TriMesh sphere = sphereMesh(Eigen::Vector3d(1.0, 2.0, 3.0), 50.0, 96, 192);
  const Plane plane{Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(1.0, 1.0, 0.5).normalized()};
  const PlaneSection section = planeSection(sphere, plane);
  ASSERT_EQ(section.curves.size(), 1u);
  const SectionCurve& curve = section.curves.front();
  EXPECT_TRUE(curve.closed);
  for (const Eigen::Vector3d& p : curve.points) {
    EXPECT_NEAR(plane.signedDistance(p), 0.0, 1e-9);
    EXPECT_NEAR((p - plane.point).norm(), 50.0, 0.05);  // on the faceted sphere: chords sag by < 0.05 mm
  }
  // Circumference 2π·50 = 314.16 mm; the polygon is a little shorter.
  EXPECT_NEAR(curve.length(), 2.0 * std::numbers::pi * 50.0, 0.3);
}

TEST(PlaneSection, ACubeCutAcrossGivesItsSquareAndAShellGivesBothSurfaces) {
  const PlaneSection square = planeSection(testing::cube(10.0), Plane{Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d::UnitZ()});
  ASSERT_EQ(square.curves.size(), 1u);
  EXPECT_TRUE(square.curves[0].closed);
  EXPECT_NEAR(square.curves[0].length(), 40.0, 1e-9);
  // The spherical shell of radii 50 and 44: two concentric circles, outer first.
  const PlaneSection shell = planeSection(testing::sphericalShell(50.0, 44.0), Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()});
  ASSERT_EQ(shell.curves.size(), 2u);
  EXPECT_NEAR(shell.curves[0].length(), 2.0 * std::numbers::pi * 50.0, 0.5);
  EXPECT_NEAR(shell.curves[1].length(), 2.0 * std::numbers::pi * 44.0, 0.5);
}

TEST(PlaneSection, AnOpenSurfaceGivesAnOpenCurveAndAMissedMeshNone) {
  const PlaneSection cut = planeSection(testing::openDisc(10.0, 48), Plane{Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d::UnitX()});
  ASSERT_EQ(cut.curves.size(), 1u);
  EXPECT_FALSE(cut.curves[0].closed);
  EXPECT_NEAR(cut.curves[0].length(), 20.0, 0.1);  // a diameter of the disc
  EXPECT_TRUE(planeSection(testing::cube(10.0), Plane{Eigen::Vector3d(0.0, 0.0, 50.0), Eigen::Vector3d::UnitZ()}).curves.empty());
}

TEST(PlaneSection, VerticesOnThePlaneCountAsAboveIt) {
  // The cube spans 0..10. Through its top face the top corners count as above: the cut runs along
  // the top square. Through its bottom face every vertex is "above": nothing is cut.
  const PlaneSection top = planeSection(testing::cube(10.0), Plane{Eigen::Vector3d(0.0, 0.0, 10.0), Eigen::Vector3d::UnitZ()});
  ASSERT_EQ(top.curves.size(), 1u);
  EXPECT_TRUE(top.curves[0].closed);
  EXPECT_NEAR(top.curves[0].length(), 40.0, 1e-9);
  EXPECT_TRUE(planeSection(testing::cube(10.0), Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}).curves.empty());
}

}  // namespace
}  // namespace calvaria
