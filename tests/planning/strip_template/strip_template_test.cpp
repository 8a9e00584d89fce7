// Strip templates (template paper, figure 2b–f) on two surfaces whose curves are known: a cylinder
// patch of radius 80 mm (120° around, 40 mm high), where the main curve is an arc of R·2π/3 and every
// vertical curve a 40 mm line, and the outer table of a shell cap (radius 50 mm, cut at z = 30 mm),
// where the main curve is a great-circle arc from rim to rim. Checked: the curves' lengths and
// places, the flat pattern (every line as long as its 3D curve, within 0.05 mm), the template mesh
// (every vertex within 0.05 mm of the bone, faces outward, the strips' area), and the refusals.
// Tolerances in mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "calvaria/planning/strip_template/outer_surface.hpp"
#include "calvaria/planning/strip_template/strip_template.hpp"
#include "calvaria/planning/strip_template/template_mesh.hpp"
#include "calvaria/planning/strip_template/template_unfolding.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

constexpr double kRadius = 80.0, kHeight = 40.0, kHalfAngle = EIGEN_PI / 3.0;

Eigen::Vector3d onCylinder(double thetaDegrees, double z) {
  const double theta = thetaDegrees * EIGEN_PI / 180.0;
  return {kRadius * std::cos(theta), kRadius * std::sin(theta), z};
}

const TriMesh& sphereCapOuterTable() {
  static const TriMesh outer = [] {
    const std::array<Plane, 1> plane{Plane{Eigen::Vector3d(0.0, 0.0, 30.0), Eigen::Vector3d::UnitZ()}};
    const BoneCut cut = cutBone(testing::sphericalShell(50.0, 44.0), plane);
    for (const TriMesh& segment : cut.segments)
      if (segment.V.col(2).minCoeff() > 29.0) return growOuterSurface(segment, Eigen::Vector3d::Zero()).surface;
    return TriMesh{};
  }();
  return outer;
}

Eigen::Vector3d onSphere(double xDegrees) {  // the great circle y = 0, angle from the top
  const double a = xDegrees * EIGEN_PI / 180.0;
  return {50.0 * std::sin(a), 0.0, 50.0 * std::cos(a)};
}

void expectFlatLengthsKept(const StripTemplate& strips, const FlatPattern& pattern) {
  ASSERT_EQ(pattern.strips.size(), strips.strips.size());
  for (std::size_t k = 0; k < strips.strips.size(); ++k)
    for (std::size_t line = 0; line < 3; ++line) {
      const FlatLine& flat = pattern.strips[k].lines[line];
      EXPECT_NEAR(flat.length(), polylineLength(strips.strips[k].lines[line]), 0.05) << strips.strips[k].id << " line " << line;
      EXPECT_DOUBLE_EQ(flat.curveLengthMm, polylineLength(strips.strips[k].lines[line]));
    }
}

void expectMeshOnBone(const TriMesh& mesh, const TriMesh& bone) {
  ASSERT_FALSE(mesh.empty());
  const SurfaceIndex index(bone);
  const Eigen::MatrixX3d normals = faceNormals(mesh);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const auto on = index.closestPoint(mesh.V.row(v).transpose());
    ASSERT_TRUE(on);
    EXPECT_LT(on->distance, 0.05) << "vertex " << v;
  }
  // Outward: the bone's normal where each face's centre lies.
  const Eigen::MatrixX3d boneNormals = faceNormals(bone);
  int inward = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d centre = faceCentroid(mesh, static_cast<int>(f));
    const auto on = index.closestPoint(centre);
    if (normals.row(f).dot(boneNormals.row(on->face)) < 0.0) ++inward;
  }
  EXPECT_EQ(inward, 0);
}

TEST(StripTemplate, OnACylinderTheCurvesAreArcsAndStraightLines) {
  const TriMesh patch = testing::cylinderPatch(kRadius, kHalfAngle, kHeight);
  const std::array<Eigen::Vector3d, 3> mainPoints{onCylinder(-40.0, 20.3), onCylinder(0.0, 19.8), onCylinder(40.0, 20.3)};
  const std::array<Eigen::Vector3d, 2> crossPoints{onCylinder(20.0, 20.0), onCylinder(-30.0, 20.0)};
  const StripTemplate strips = makeStripTemplate(patch, mainPoints, crossPoints);

  // The points snap onto the 1° facets, whose normals lean by up to 0.5°: curves a few µm off.
  // The main plane is horizontal (the points rise as much on either side) through their mean height,
  // 0.24 mm rms from them, up along +z: (along +θ) × ẑ is outward.
  EXPECT_NEAR(std::abs(strips.mainPlane.normal.z()), 1.0, 1e-9);
  EXPECT_GT(strips.mainPlane.normal.z(), 0.0);
  EXPECT_NEAR(strips.mainPlane.point.z(), 20.1333, 1e-3);
  EXPECT_NEAR(strips.mainPlaneRmsMm, 0.2357, 1e-3);
  ASSERT_EQ(strips.strips.size(), 3u);
  EXPECT_EQ(strips.strips[0].id, "H");
  EXPECT_EQ(strips.strips[1].id, "V1");  // at −30°, nearer the main curve's start
  EXPECT_EQ(strips.strips[2].id, "V2");

  // The 1° facets shorten the arc by a factor sin(0.5°)/0.5° (1.3e-5).
  const double arc = kRadius * 2.0 * kHalfAngle;
  const TemplateStrip& main = strips.mainStrip();
  for (const Polyline& line : main.lines) EXPECT_NEAR(polylineLength(line), arc, 0.01);
  EXPECT_LT(main.lines[kCentreLine].front().y(), 0.0);  // runs from −60° to +60°
  EXPECT_NEAR(main.lines[kLowSideLine].front().z(), strips.mainPlane.point.z() - 2.5, 1e-3);
  EXPECT_NEAR(main.lines[kHighSideLine].front().z(), strips.mainPlane.point.z() + 2.5, 1e-3);

  const TemplateStrip& v1 = strips.strips[1];
  EXPECT_NEAR(v1.mainPosition, kRadius * (30.0 * EIGEN_PI / 180.0), 0.02);
  for (std::size_t line = 0; line < 3; ++line) {
    EXPECT_NEAR(polylineLength(v1.lines[line]), kHeight, 1e-6);
    EXPECT_LT(v1.lines[line].front().z(), v1.lines[line].back().z());  // bottom to top
    EXPECT_NEAR(v1.crossing[line], strips.mainPlane.point.z(), 1e-3);
  }
  // The sides stand 2.5 mm either side of the cross-plane, the low one towards the main curve's start.
  EXPECT_NEAR(v1.plane.signedDistance(v1.lines[kLowSideLine].front()), -2.5, 1e-9);
  EXPECT_NEAR(v1.plane.signedDistance(v1.lines[kHighSideLine].front()), 2.5, 1e-9);

  const FlatPattern pattern = unfoldTemplate(strips);
  expectFlatLengthsKept(strips, pattern);
  const FlatStrip& flatV1 = pattern.strips[1];
  EXPECT_NEAR(flatV1.lines[kCentreLine].start.x(), v1.mainPosition, 1e-9);
  EXPECT_NEAR(flatV1.lines[kCentreLine].start.y(), -strips.mainPlane.point.z(), 1e-3);
  EXPECT_NEAR(flatV1.lines[kLowSideLine].start.x(), v1.mainPosition - 2.5, 1e-9);
  // The cut outline: the main strip and two crossing strips make one region of area
  // w·L + 2·w·(40 − w), their ends square on a cylinder.
  ASSERT_EQ(pattern.cutOutline.size(), 1u);
  double twiceArea = 0.0;
  const auto& ring = pattern.cutOutline[0];
  for (std::size_t k = 0; k < ring.size(); ++k)
    twiceArea += ring[k].x() * ring[(k + 1) % ring.size()].y() - ring[(k + 1) % ring.size()].x() * ring[k].y();
  EXPECT_NEAR(0.5 * twiceArea, 5.0 * arc + 2.0 * 5.0 * (kHeight - 5.0), 0.5);
  EXPECT_NEAR(pattern.bounds.sizes().x(), arc, 0.01);
  EXPECT_NEAR(pattern.bounds.sizes().y(), kHeight, 1e-3);

  const TriMesh mesh = stripTemplateMesh(strips);
  expectMeshOnBone(mesh, patch);
  EXPECT_EQ(meshStatistics(mesh).components, 1);

  // Points given the other way round: the pattern still prints with the top (+z) up, so the curve
  // still runs from −60° to +60°.
  const std::array<Eigen::Vector3d, 3> reversed{mainPoints[2], mainPoints[1], mainPoints[0]};
  const StripTemplate turned = makeStripTemplate(patch, reversed, crossPoints);
  EXPECT_GT(turned.mainPlane.normal.z(), 0.0);
  EXPECT_LT(turned.mainStrip().lines[kCentreLine].front().y(), 0.0);
  // The mesh's area is the bone's between the strips' planes (chords of a 1° polygon: within 0.2 %).
  const double area = meshStatistics(mesh).area;
  const double sideArc = kRadius * std::asin(2.5 / kRadius);  // a cross-plane's side, measured on the arc
  EXPECT_NEAR(area, 5.0 * arc + 2.0 * (2.0 * sideArc) * (kHeight - 5.0), 0.002 * area);
}

TEST(StripTemplate, OnTheOuterTableOfAShellCapTheMainCurveRunsRimToRim) {
  const TriMesh& outer = sphereCapOuterTable();
  ASSERT_FALSE(outer.empty());
  const std::array<Eigen::Vector3d, 4> mainPoints{onSphere(-25.0), onSphere(-8.0), onSphere(9.0), onSphere(26.0)};
  const std::array<Eigen::Vector3d, 3> crossPoints{onSphere(-20.0), onSphere(0.0), onSphere(18.0)};
  const StripTemplate strips = makeStripTemplate(outer, mainPoints, crossPoints);
  // The points snap onto the sphere's facets, a few µm off the circle.
  EXPECT_NEAR(std::abs(strips.mainPlane.normal.y()), 1.0, 1e-4);
  EXPECT_LT(strips.mainPlaneRmsMm, 0.01);
  // A great-circle arc from rim (z = 30) to rim: 2·R·acos(30/50), drawn on a 96 × 192 sphere.
  const double arc = 2.0 * 50.0 * std::acos(30.0 / 50.0);
  EXPECT_NEAR(polylineLength(strips.mainStrip().lines[kCentreLine]), arc, 0.05);
  ASSERT_EQ(strips.strips.size(), 4u);
  for (const TemplateStrip& strip : strips.strips)
    for (const Polyline& line : strip.lines) {
      EXPECT_NEAR(line.front().z(), 30.0, 0.05) << strip.id;  // every curve runs to the rim
      EXPECT_NEAR(line.back().z(), 30.0, 0.05) << strip.id;
    }
  // V2 stands at the top: its centre is the great circle x = 0, as long as the main curve.
  EXPECT_NEAR(polylineLength(strips.strips[2].lines[kCentreLine]), arc, 0.05);
  EXPECT_NEAR(strips.strips[2].crossing[kCentreLine], 0.5 * arc, 0.05);

  const FlatPattern pattern = unfoldTemplate(strips);
  expectFlatLengthsKept(strips, pattern);
  EXPECT_EQ(pattern.cutOutline.size(), 1u);
  const TriMesh mesh = stripTemplateMesh(strips);
  expectMeshOnBone(mesh, outer);
  EXPECT_EQ(meshStatistics(mesh).components, 1);  // the vertical strips' parts join the horizontal strip
}

TEST(StripTemplate, BadPointsAndWidthsAreRefusedSayingWhich) {
  const TriMesh patch = testing::cylinderPatch(kRadius, kHalfAngle, kHeight);
  const std::array<Eigen::Vector3d, 2> mainPoints{onCylinder(-40.0, 20.0), onCylinder(40.0, 20.0)};
  const auto refusal = [&](std::span<const Eigen::Vector3d> main, std::span<const Eigen::Vector3d> cross, double width = kStripWidthMm) {
    try {
      makeStripTemplate(patch, main, cross, StripTemplateOptions{width});
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("(accepted)");
  };
  const std::array<Eigen::Vector3d, 1> one{onCylinder(0.0, 20.0)};
  EXPECT_NE(refusal(one, {}).find("at least two points"), std::string::npos);
  const std::array<Eigen::Vector3d, 2> offBone{onCylinder(-40.0, 20.0), onCylinder(40.0, 20.0) * 1.1};
  EXPECT_NE(refusal(offBone, {}).find("main point 2"), std::string::npos) << refusal(offBone, {});
  // A V of points describes no plane perpendicular to the bone: the first lies 6.7 mm off it.
  const std::array<Eigen::Vector3d, 3> vee{onCylinder(-40.0, 10.0), onCylinder(0.0, 30.0), onCylinder(40.0, 10.0)};
  EXPECT_NE(refusal(vee, {}).find("main point 1 lies 6.7 mm from the main intersection curve"), std::string::npos) << refusal(vee, {});
  const std::array<Eigen::Vector3d, 1> offCurve{onCylinder(0.0, 30.0)};
  EXPECT_NE(refusal(mainPoints, offCurve).find("cross point 1"), std::string::npos);
  const std::array<Eigen::Vector3d, 1> atTheEnd{onCylinder(59.0, 20.0)};
  EXPECT_NE(refusal(mainPoints, atTheEnd).find("would run off"), std::string::npos);
  const std::array<Eigen::Vector3d, 2> tooClose{onCylinder(0.0, 20.0), onCylinder(2.0, 20.0)};
  EXPECT_NE(refusal(mainPoints, tooClose).find("overlap"), std::string::npos);
  EXPECT_NE(refusal(mainPoints, {}, 60.0).find("narrower"), std::string::npos) << refusal(mainPoints, {}, 60.0);
  EXPECT_NE(refusal(mainPoints, {}, -1.0).find("positive"), std::string::npos);
  const std::array<Eigen::Vector3d, 2> nan{Eigen::Vector3d(NAN, 0, 0), onCylinder(40.0, 20.0)};
  EXPECT_NE(refusal(nan, {}).find("main point 1 is not a number"), std::string::npos);
}

}  // namespace
}  // namespace calvaria
