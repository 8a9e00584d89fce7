// The mid-sagittal plane found by mirror ICP, on shapes whose plane of symmetry is known.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/symmetry_plane.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// An egg-like closed surface mirror-symmetric about x = 0 only: a sphere stretched differently front
// and back and top and bottom, so that no other plane is a symmetry.
TriMesh lopsidedEgg() {
  TriMesh egg = testing::uvSphere(1.0, 64, 128);
  for (Eigen::Index v = 0; v < egg.V.rows(); ++v) {
    const double x = egg.V(v, 0), y = egg.V(v, 1), z = egg.V(v, 2);
    egg.V.row(v) << 65.0 * x, (y > 0 ? 95.0 : 80.0) * y + 6.0 * z * z, (z > 0 ? 70.0 : 55.0) * z + 8.0 * y * y;
  }
  return egg;
}

// The known pose: rotated 12° about z and 7° about y, moved into patient coordinates.
const Eigen::Matrix3d kRotation =
    (Eigen::AngleAxisd(12.0 * kDegree, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(7.0 * kDegree, Eigen::Vector3d::UnitY()))
        .toRotationMatrix();
const Eigen::Vector3d kShift(310.0, -40.0, 470.0);

void expectPlane(const Plane& found, const Plane& truth, double degrees, double mm) {
  EXPECT_LT(std::acos(std::min(1.0, std::abs(found.normal.dot(truth.normal)))), degrees * kDegree)
      << "normal " << found.normal.transpose() << " vs " << truth.normal.transpose();
  EXPECT_LT(std::abs(truth.signedDistance(found.point)), mm);
}

TEST(SymmetryPlane, FindsTheMirrorPlaneOfAPosedShape) {
  // Within 0.2° and 0.1 mm: the egg is exactly symmetric; what remains is sampling.
  TriMesh egg = lopsidedEgg();
  transformMesh(egg, kRotation, kShift);
  const SymmetryPlaneResult result = estimateSymmetryPlane(egg);
  expectPlane(result.plane, Plane{kShift, kRotation * Eigen::Vector3d::UnitX()}, 0.2, 0.1);
  EXPECT_LT(result.rmsDistance, 0.5);
}

TEST(SymmetryPlane, ADefectOnOneSideDoesNotTiltThePlane) {
  // A 30 mm bite out of one side: trimming the worst 20 % of pairs keeps the plane within 0.5° and
  // 0.5 mm; excluding the defect region as well keeps it as good as without the defect.
  TriMesh egg = lopsidedEgg();
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(65.0, 10.0, 10.0);
  spec.radius = 30.0;
  spec.shape = DefectShape::Sphere;
  TriMesh bitten = makeDefect(egg, spec).defective;
  transformMesh(bitten, kRotation, kShift);
  const Plane truth{kShift, kRotation * Eigen::Vector3d::UnitX()};
  expectPlane(estimateSymmetryPlane(bitten).plane, truth, 0.5, 0.5);

  SymmetryPlaneOptions options;
  options.excludeCentre = kRotation * spec.centre + kShift;
  options.excludeRadius = spec.radius + 5.0;
  expectPlane(estimateSymmetryPlane(bitten, options).plane, truth, 0.3, 0.3);
}

TEST(SymmetryPlane, BundledSkullIsSymmetricAboutItsMidSagittalPlane) {
  // The bundled skull is in LPS with its mid-sagittal plane near x = 0: the normal lies within 3° of
  // the x axis, and mirroring leaves the inlier surface within 1.5 mm RMS of itself (real skulls
  // are not perfectly symmetric).
  const TriMesh skull = readMesh(std::filesystem::path(CALVARIA_ASSETS) / "meshes" / "skull.obj");
  const SymmetryPlaneResult result = estimateSymmetryPlane(skull);
  EXPECT_LT(std::acos(std::abs(result.plane.normal.x())), 3.0 * kDegree) << result.plane.normal.transpose();
  EXPECT_LT(std::abs(result.plane.signedDistance(Eigen::Vector3d::Zero())), 5.0);
  EXPECT_LT(result.rmsDistance, 1.5);
}

}  // namespace
}  // namespace calvaria
