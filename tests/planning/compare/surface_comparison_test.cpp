// The deviation analysis on shapes whose answer is known: the bundled skull moved by a known motion
// (ICP finds it back, from the whole skull or from a partial scan with stray points), concentric
// spheres a millimetre apart (every deviation +1 mm outside, -1 mm inside, against a mesh and a point
// cloud), a region round a point, and the refusals (no overlap, an empty region). mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numeric>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/compare/surface_comparison.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"

namespace calvaria {
namespace {

const TriMesh& skull() {
  static const TriMesh mesh = readMesh(std::string(CALVARIA_ASSETS) + "/meshes/skull_low_resolution.obj");
  return mesh;
}

RigidMotion smallMotion() {
  RigidMotion m;
  const Eigen::Vector3d centre = skull().V.colwise().mean().transpose();
  m.rotation = Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d(0.3, 0.5, 0.8).normalized()).toRotationMatrix();
  m.translation = centre - m.rotation * centre + Eigen::Vector3d(2.0, -1.5, 1.0);
  return m;
}

// How far apart two motions put the skull's points, at most.
double largestDifferenceMm(const RigidMotion& a, const RigidMotion& b) {
  return (moved(skull().V, a) - moved(skull().V, b)).rowwise().norm().maxCoeff();
}

TEST(SurfaceComparison, IcpFindsAKnownMotionOfTheSkullBack) {
  TriMesh a = skull();
  const RigidMotion m = smallMotion();
  transformMesh(a, m.rotation, m.translation);
  const SurfaceComparison c = compareSurfaces(a, skull());
  EXPECT_LT(largestDifferenceMm(m.then(c.motion), RigidMotion{}), 0.01);
  EXPECT_LT(c.statistics.unsignedMm.mean, 0.001);
  EXPECT_LT(c.alignmentRmsMm, 0.001);
  EXPECT_EQ(c.statistics.count, static_cast<std::size_t>(skull().V.rows()));
}

TEST(SurfaceComparison, ATrimmedIcpMatchesAPartialScanWithStrayPoints) {
  // The vault only (the upper half of the skull's points), as a scanner sees it, and one point in ten
  // lifted 4 mm off the bone (spray, a clamp).
  const RigidMotion m = smallMotion();
  const double middle = 0.5 * (skull().V.col(2).minCoeff() + skull().V.col(2).maxCoeff());
  const Eigen::MatrixX3d normals = vertexNormals(skull());
  std::vector<Eigen::RowVector3d> scan;
  for (Eigen::Index v = 0; v < skull().V.rows(); ++v) {
    if (skull().V(v, 2) < middle) continue;
    scan.push_back(skull().V.row(v) + (scan.size() % 10 == 0 ? 4.0 : 0.0) * normals.row(v));
  }
  TriMesh cloud;
  cloud.V.resize(static_cast<Eigen::Index>(scan.size()), 3);
  for (std::size_t i = 0; i < scan.size(); ++i) cloud.V.row(static_cast<Eigen::Index>(i)) = scan[i];
  cloud.V = moved(cloud.V, m);
  ComparisonOptions options;
  options.thinningMm = 0.0;
  const SurfaceComparison c = compareSurfaces(cloud, skull(), options);
  EXPECT_LT(largestDifferenceMm(m.then(c.motion), RigidMotion{}), 0.05);
  // The lifted points read +4 mm; the others 0.
  EXPECT_NEAR(c.statistics.signedMm.max, 4.0, 0.05);
  EXPECT_NEAR(c.statistics.shareWithin05, 0.9, 0.01);
}

TEST(SurfaceComparison, SurfacesThatDoNotOverlapAreRefused) {
  TriMesh far = skull();
  transformMesh(far, Eigen::Matrix3d::Identity(), Eigen::Vector3d(300.0, 0.0, 0.0));
  try {
    compareSurfaces(far, skull());
    FAIL() << "surfaces 300 mm apart were aligned";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("do not overlap"), std::string::npos) << e.what();
  }
  // Without alignment they are measured where they lie.
  ComparisonOptions none;
  none.alignment = AlignmentMethod::None;
  EXPECT_GT(compareSurfaces(far, skull(), none).statistics.unsignedMm.mean, 100.0);
}

TEST(SurfaceComparison, ConcentricSpheresAMillimetreApartDeviateByAMillimetre) {
  const TriMesh outer = sphereMesh(Eigen::Vector3d::Zero(), 51.0, 90, 180), inner = sphereMesh(Eigen::Vector3d::Zero(), 50.0, 90, 180);
  ComparisonOptions none;
  none.alignment = AlignmentMethod::None;
  // The facets lie up to r(1 - cos(π/180)) = 0.008 mm inside the sphere.
  const SurfaceComparison outside = compareSurfaces(outer, inner, none);
  EXPECT_NEAR(outside.statistics.signedMm.mean, 1.0, 0.01);
  EXPECT_GT(outside.statistics.signedMm.min, 0.98);
  EXPECT_EQ(outside.statistics.shareWithin05, 0.0);
  EXPECT_EQ(outside.statistics.shareWithin2, 1.0);
  const SurfaceComparison inside = compareSurfaces(inner, outer, none);
  EXPECT_NEAR(inside.statistics.signedMm.mean, -1.0, 0.01);
  EXPECT_LT(inside.statistics.signedMm.max, -0.98);
  EXPECT_NEAR(inside.statistics.unsignedMm.mean, 1.0, 0.01);

  // Against the inner sphere as a point cloud (about 0.5 mm apart): point to nearest point, so a
  // little over 1 mm, the side still told by the normals estimated from the cloud.
  TriMesh cloud;
  cloud.V = sphereMesh(Eigen::Vector3d::Zero(), 50.0, 300, 600).V;
  const SurfaceComparison toCloud = compareSurfaces(outer, cloud, none);
  EXPECT_GE(toCloud.statistics.signedMm.min, 0.99);
  EXPECT_LT(toCloud.statistics.signedMm.mean, 1.05);
  EXPECT_LT(compareSurfaces(inner, TriMesh{sphereMesh(Eigen::Vector3d::Zero(), 51.0, 300, 600).V, {}}, none).statistics.signedMm.max, -0.99);
}

TEST(SurfaceComparison, ARegionRoundAPointMeasuresOnlyThere) {
  const TriMesh outer = sphereMesh(Eigen::Vector3d::Zero(), 51.0, 90, 180), inner = sphereMesh(Eigen::Vector3d::Zero(), 50.0, 90, 180);
  ComparisonOptions options;
  options.alignment = AlignmentMethod::None;
  options.region.centre = Eigen::Vector3d(0.0, 0.0, 51.0);
  options.region.radiusMm = 10.0;
  const SurfaceComparison c = compareSurfaces(outer, inner, options);
  EXPECT_GT(c.statistics.count, 10u);
  EXPECT_LT(c.statistics.count, static_cast<std::size_t>(outer.V.rows()) / 20);
  for (Eigen::Index i = 0; i < c.points.rows(); ++i) EXPECT_LE((c.points.row(i) - Eigen::RowVector3d(0, 0, 51)).norm(), 10.0 + 1e-9);
  // Every vertex still gets its deviation, for the colour map.
  EXPECT_EQ(c.vertexSignedMm.size(), static_cast<std::size_t>(outer.V.rows()));
  options.region.centre = Eigen::Vector3d(0.0, 0.0, 500.0);
  EXPECT_THROW(compareSurfaces(outer, inner, options), Error);
}

TEST(DeviationStatistics, OfAKnownListAndItsHistogram) {
  std::vector<double> values(100);
  std::iota(values.begin(), values.end(), 1.0);  // 1 .. 100 mm
  values.push_back(-0.25);
  const DeviationStatistics s = deviationStatistics(values);
  EXPECT_EQ(s.count, 101u);
  EXPECT_DOUBLE_EQ(s.signedMm.min, -0.25);
  EXPECT_DOUBLE_EQ(s.signedMm.max, 100.0);
  EXPECT_NEAR(s.signedMm.mean, 5050.0 / 101.0 - 0.25 / 101.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.signedMm.p50, 50.0);  // sorted[50] of -0.25, 1, 2, ...
  EXPECT_DOUBLE_EQ(s.signedMm.p99, 99.0);
  EXPECT_DOUBLE_EQ(s.unsignedMm.min, 0.25);
  EXPECT_NEAR(s.shareWithin1, 2.0 / 101.0, 1e-12);
  const DeviationHistogram h = deviationHistogram(values);
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), std::size_t{0}), 101u);
  EXPECT_DOUBLE_EQ(h.highMm(), 100.0);  // p99 = 99 rounds up to 100
  EXPECT_DOUBLE_EQ(h.lowMm, -100.0);
  EXPECT_EQ(h.counts.back(), 6u);  // 95 .. 99 and 100, beyond the end
}

}  // namespace
}  // namespace calvaria
