// Reference surfaces: the mirrored, fitted skull and the fitted sphere reproduce the missing bone.
#include <gtest/gtest.h>

#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/reference_surface.hpp"
#include "calvaria/planning/implant/symmetry_plane.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "calvaria/planning/spatial/point_index.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

// Mean distance from points to a surface, through a dense sampling of the surface (0.2 mm spacing
// for these sizes, so the measuring error is below 0.05 mm).
double meanDistance(const Eigen::MatrixX3d& points, const TriMesh& surface) {
  const Eigen::MatrixX3d dense = sampleSurface(surface, 400000);
  const detail::PointIndex index(dense);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) sum += std::sqrt(index.closest(points.row(i).transpose()).second);
  return sum / static_cast<double>(points.rows());
}

TEST(TemplateSurface, MirroredTemplateRestoresAOneSidedDefect) {
  // A shell symmetric about x = 0 only (an egg, 7 mm of bone) with a 25 mm defect on its left side. The
  // outer surface that was removed lies within 0.3 mm (mean) of the mirrored, fitted reference.
  TriMesh outer = testing::uvSphere(1.0, 64, 128);
  for (Eigen::Index v = 0; v < outer.V.rows(); ++v) {
    const double x = outer.V(v, 0), y = outer.V(v, 1), z = outer.V(v, 2);
    outer.V.row(v) << 70.0 * x, (y > 0 ? 95.0 : 85.0) * y, (z > 0 ? 75.0 : 60.0) * z;
  }
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(70.0, 5.0, 10.0);
  spec.radius = 25.0;
  spec.shape = DefectShape::Sphere;
  const DefectResult defect = makeDefect(outer, spec);

  const DefectRegion region{spec.centre, spec.radius, 20.0};
  SymmetryPlaneOptions options;
  options.excludeCentre = spec.centre;
  options.excludeRadius = spec.radius + 5.0;
  const Plane plane = estimateSymmetryPlane(defect.defective, options).plane;
  const MirroredReference mirrored = mirroredReference(defect.defective, plane, region);
  EXPECT_LT(mirrored.rmsOnRing, 0.3);

  // The removed outer surface: the original surface inside the defect ball.
  std::vector<bool> outsideDefect(static_cast<std::size_t>(outer.F.rows()));
  for (Eigen::Index f = 0; f < outer.F.rows(); ++f)
    outsideDefect[static_cast<std::size_t>(f)] = (outer.V.row(outer.F(f, 0)).transpose() - spec.centre).norm() > spec.radius - 3.0;
  const Eigen::MatrixX3d missing = sampleSurface(outer, 2000, &outsideDefect);
  ASSERT_GT(missing.rows(), 0);
  EXPECT_LT(meanDistance(missing, mirrored.mesh), 0.3);
}

TEST(TemplateSurface, SphereFitIsExactOnASphere) {
  const Eigen::Vector3d centre(120.0, -35.0, 410.0);
  const Eigen::MatrixX3d points = sampleSurface(testing::uvSphere(75.0, 64, 128, centre), 3000);
  const SphereFit fit = fitSphere(points);
  // The faceted sphere's sample points lie up to 0.02 mm inside the true sphere.
  EXPECT_LT((fit.centre - centre).norm(), 0.02);
  EXPECT_NEAR(fit.radius, 75.0, 0.03);
}

TEST(TemplateSurface, SphereTemplateOfAShellFollowsTheOuterTable) {
  // On a spherical shell the ring's outer table is a sphere of radius 80: the reference is that sphere,
  // not one through both tables.
  const TriMesh shell = testing::sphericalShell(80.0, 73.0);
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(0.0, 0.0, 80.0);
  spec.radius = 30.0;
  const DefectResult defect = makeDefect(shell, spec);
  const SphereReference sphere = sphereReference(defect.defective, DefectRegion{spec.centre, spec.radius, 20.0});
  EXPECT_NEAR(sphere.sphere.radius, 80.0, 0.1);
  EXPECT_LT(sphere.sphere.centre.norm(), 0.2);
}

TEST(TemplateSurface, PlanarPointsAreRefused) {
  Eigen::MatrixX3d flat(50, 3);
  for (int i = 0; i < 50; ++i) flat.row(i) << i % 7, i / 7, 0.0;
  EXPECT_THROW(fitSphere(flat), Error);
}

}  // namespace
}  // namespace calvaria
