// The outer bone surface from contours: periodic splines, the quad mesh, and the whole chain on a
// shell with a defect, on the bundled mask and on another person's skull mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/ct/outer_bone_surface.hpp"
#include "calvaria/planning/ct/outer_table_agreement.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace calvaria {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Eigen::Vector2d> circlePoints(double radius, int count, double noise, double gapFrom = 0.0, double gapTo = 0.0) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-noise, noise);
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * kPi * k / count;
    if (angle >= gapFrom && angle < gapTo) continue;
    points.push_back((radius + jitter(random)) * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return points;
}

TEST(PeriodicSpline, MeetsTheImposedAccuracyWithFewControlPoints) {
  const std::vector<Eigen::Vector2d> points = circlePoints(60.0, 300, 0.4);
  const PeriodicSplineFit fit = fitPeriodicSpline(points);
  EXPECT_TRUE(fit.met);
  EXPECT_DOUBLE_EQ(fit.imposedMm, 1.0);
  EXPECT_LE(fit.obtainedMm, 1.0);
  EXPECT_LT(fit.spline.controlPoints().size(), 60u);  // an approximation, not an interpolation
  for (const Eigen::Vector2d& p : fit.spline.sampleEvenly(100)) EXPECT_NEAR(p.norm(), 60.0, 0.5);
  // Tighter accuracy, more control points.
  PeriodicSplineOptions tight;
  tight.maximumDeviationMm = 0.45;
  const PeriodicSplineFit tighter = fitPeriodicSpline(points, tight);
  EXPECT_TRUE(tighter.met);
  EXPECT_GT(tighter.spline.controlPoints().size(), fit.spline.controlPoints().size());
}

TEST(PeriodicSpline, IsTighterOnShortContoursAndCarriesTheCurvatureAcrossAGap) {
  const PeriodicSplineFit small = fitPeriodicSpline(circlePoints(8.0, 100, 0.0));
  EXPECT_NEAR(small.imposedMm, 0.01 * 2.0 * kPi * 8.0, 0.01);  // 1 % of a 50 mm outline
  EXPECT_LE(small.obtainedMm, small.imposedMm);
  // 40° without points (56 mm of a 80 mm radius outline): the bridge stays near the circle.
  const PeriodicSplineFit bridged = fitPeriodicSpline(circlePoints(80.0, 300, 0.2, 0.5, 0.5 + 40.0 * kPi / 180.0));
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double angle = 0.5 + k * kPi / 180.0;
    const Eigen::Vector2d p = bridged.spline.at(bridged.spline.nearestParameter(80.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle))));
    worst = std::max(worst, std::abs(p.norm() - 80.0));
  }
  EXPECT_LT(worst, 1.5) << "a straight chord would sag " << 80.0 * (1.0 - std::cos(20.0 * kPi / 180.0)) << " mm";
  EXPECT_THROW(fitPeriodicSpline({{0, 0}, {1, 0}, {0, 1}}), Error);
  PeriodicSplineOptions none;
  none.maximumDeviationMm = 0.0;
  EXPECT_THROW(fitPeriodicSpline(circlePoints(10.0, 50, 0.0), none), Error);
}

TEST(QuadSurface, MatchesLayersByTheirBestShiftAndClosesTheTop) {
  std::vector<SurfaceLayer> layers;
  for (int l = 0; l < 5; ++l) {
    SurfaceLayer layer;
    layer.frame.origin = Eigen::Vector3d(0, 0, 10.0 * l);
    const double radius = 50.0 - 8.0 * l;
    for (int k = 0; k < 40; ++k) {
      const double angle = 2.0 * kPi * (k + 7 * l) / 40;  // each layer starts 7 points further round
      layer.points.push_back(radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    layers.push_back(layer);
  }
  std::vector<Eigen::Vector3d> a, b;
  for (const auto& p : layers[0].points) a.push_back(layers[0].frame.lift(p));
  for (const auto& p : layers[1].points) b.push_back(layers[1].frame.lift(p));
  EXPECT_EQ(correspondLayers(a, b).shift, 40 - 7);
  const QuadMesh mesh = quadSurfaceFromLayers(layers);
  EXPECT_EQ(mesh.Q.rows(), 4 * 40);
  EXPECT_EQ(mesh.T.rows(), 40 - 2);
  const TriMesh triangles = mesh.triangulated();
  for (Eigen::Index f = 0; f < triangles.F.rows(); ++f) {
    const Eigen::Vector3d p0 = triangles.V.row(triangles.F(f, 0)), p1 = triangles.V.row(triangles.F(f, 1)), p2 = triangles.V.row(triangles.F(f, 2));
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    const Eigen::Vector3d centroid = (p0 + p1 + p2) / 3.0;
    EXPECT_GT(n.dot(centroid - Eigen::Vector3d(0, 0, 0)), 0.0) << "face " << f << " faces inwards";
    // Matched points stay on the same meridian: no quad twists round the axis.
    if (f < 2 * mesh.Q.rows()) {
      EXPECT_LT((p0 - p1).norm(), 15.0);
    }
  }
  EXPECT_NE(formatQuadObj(mesh).find("\nf 1 2 75 74\n"), std::string::npos);
}

// A skull-like shell (an ellipsoid 6 mm thick, cut off below by the volume) with a 24 mm defect
// through it, stored as a uint8 mask on a 0.9 x 0.9 x 1.25 mm grid.
struct ShellCase {
  Volume volume;
  Eigen::Vector3d centre{0.0, 0.0, 30.0}, semiAxes{80.0, 68.0, 72.0}, defectAxis = Eigen::Vector3d(1, 0, 1).normalized();
  double defectRadius = 12.0;
  // The outer ellipsoid's radial distance along the ray from the centre (> 0 outside).
  double radialOffset(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = (p - centre).cwiseQuotient(semiAxes);
    return (p - centre).norm() * (1.0 - 1.0 / q.norm());
  }
  bool overDefect(const Eigen::Vector3d& p, double margin) const {
    const Eigen::Vector3d d = p - centre;
    return d.dot(defectAxis) > 0.0 && (d - d.dot(defectAxis) * defectAxis).norm() < defectRadius + margin;
  }
};

ShellCase shellWithDefect() {
  ShellCase shell;
  Volume& v = shell.volume;
  v.size = {190, 165, 90};
  v.spacing = Eigen::Vector3d(0.9, 0.9, 1.25);
  v.origin = Eigen::Vector3d(-85.0, -74.0, 0.0);
  v.type = ScalarType::UInt8;
  v.data.assign(v.voxelCount(), std::byte{0});
  const Eigen::Vector3d inner = shell.semiAxes - Eigen::Vector3d::Constant(6.0);
  for (int k = 0; k < v.size[2]; ++k)
    for (int j = 0; j < v.size[1]; ++j)
      for (int i = 0; i < v.size[0]; ++i) {
        const Eigen::Vector3d p = v.position(Eigen::Vector3d(i, j, k));
        const double outerValue = (p - shell.centre).cwiseQuotient(shell.semiAxes).squaredNorm();
        const double innerValue = (p - shell.centre).cwiseQuotient(inner).squaredNorm();
        if (outerValue <= 1.0 && innerValue > 1.0 && !shell.overDefect(p, 0.0)) v.data[v.index(i, j, k)] = std::byte{1};
      }
  return shell;
}

TEST(OuterBoneSurface, FollowsTheOuterTableAndSplinesAcrossADefect) {
  const ShellCase shell = shellWithDefect();
  OuterBoneSurfaceOptions options;
  options.contours.threshold = kMaskThreshold;
  const OuterBoneSurface surface = outerBoneSurface(shell.volume, options);
  const OuterBoneSurfaceReport& r = surface.report;
  EXPECT_EQ(r.counts.slices, 90);
  EXPECT_GE(r.slicesUsed, 70);  // the vault from the volume's floor to the top
  EXPECT_EQ(r.quads, (r.slicesUsed - 1) * kPointsPerSpline);
  EXPECT_EQ(r.capTriangles, kPointsPerSpline - 2);
  EXPECT_EQ(r.splinesMissingAccuracy, 0);
  EXPECT_LE(r.obtainedMm.mean, r.imposedMm.mean);
  EXPECT_GT(r.raysWithoutBone, 0);  // the defect's
  EXPECT_GT(r.counts.innerRemoved, 50);
  double worstOnBone = 0.0, worstOverDefect = 0.0;
  for (Eigen::Index v = 0; v < surface.mesh.V.rows(); ++v) {
    const Eigen::Vector3d p = surface.mesh.V.row(v);
    const double offset = std::abs(shell.radialOffset(p));
    if (shell.overDefect(p, -1.0)) worstOverDefect = std::max(worstOverDefect, offset);
    else if (!shell.overDefect(p, 4.0)) worstOnBone = std::max(worstOnBone, offset);
  }
  EXPECT_LT(worstOnBone, 1.25) << "within one voxel of the outer table";       // never on the inner table, 6 mm in
  EXPECT_LT(worstOverDefect, 1.0) << "the splines bridge the 24 mm defect";  // measured 0.63 mm
  EXPECT_GT(worstOverDefect, 0.0);
  // The same against the iso-surface, by rays from the centre.
  MeshFromVolumeOptions isoOptions;
  isoOptions.iso = kMaskThreshold;
  const TriMesh iso = meshFromVolume(shell.volume, isoOptions).mesh;
  const OuterTableAgreement a = compareWithOuterTable(surface.mesh.triangulated(), iso, shell.centre, {4000, 1.25});
  EXPECT_GT(a.compared, 1500);
  EXPECT_GT(a.withinTolerance, 0.95);
  EXPECT_LT(a.insideShare, 0.005);
  EXPECT_LT(a.medianMm, 0.5);
}

TEST(OuterBoneSurface, OnTheBundledMaskItIsTheVaultWithinOneVoxel) {
  const Volume volume = readVolume(std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd");
  OuterBoneSurfaceOptions options;
  options.contours.threshold = kMaskThreshold;
  const OuterBoneSurface surface = outerBoneSurface(volume, options);
  const OuterBoneSurfaceReport& r = surface.report;
  EXPECT_GT(r.slicesUsed, 90);  // measured 110: 440.5 to 538.4 mm
  EXPECT_GT(r.counts.loopsRemoved[0], 10);
  EXPECT_EQ(r.splinesMissingAccuracy, 0);
  EXPECT_NEAR(r.imposedMm.mean, 1.0, 0.05);
  EXPECT_LT(r.obtainedMm.mean, 1.0);
  EXPECT_LT(r.triangles, 40000);  // against the iso-surface's 1.9 million
  MeshFromVolumeOptions isoOptions;
  isoOptions.iso = kMaskThreshold;
  isoOptions.largestComponentOnly = true;
  const TriMesh iso = meshFromVolume(volume, isoOptions).mesh;
  const TriMesh outer = surface.mesh.triangulated();
  const OuterTableAgreement a = compareWithOuterTable(outer, iso, outer.V.colwise().mean().transpose(), {6000, 1.0});
  // Measured: 97.7 % within 1 mm, 0.9 % inside, 1.4 % outside (the mask's holes, bridged), median 0.19 mm.
  EXPECT_GT(a.withinTolerance, 0.95);
  EXPECT_LT(a.insideShare, 0.02);
  EXPECT_LT(a.medianMm, 0.3);
}

TEST(OuterBoneSurface, AnotherPersonsSkullMeshResliced) {
  const TriMesh skull = readMesh(std::filesystem::path(CALVARIA_ASSETS) / "meshes" / "skull.obj");
  const OuterBoneSurface surface = outerBoneSurface(contoursFromMesh(skull, {Eigen::Vector3d::UnitZ(), 1.0}), {});
  EXPECT_GT(surface.report.slicesUsed, 60);  // measured 81: the vault above the brow
  const TriMesh outer = surface.mesh.triangulated();
  const OuterTableAgreement a = compareWithOuterTable(outer, skull, outer.V.colwise().mean().transpose(), {6000, 1.0});
  // Measured: 99.5 % within 1 mm, median 0.11 mm.
  EXPECT_GT(a.withinTolerance, 0.98);
  EXPECT_LT(a.medianMm, 0.2);
}

TEST(OuterBoneSurface, RefusesWhatCannotMakeOne) {
  const ShellCase shell = shellWithDefect();
  OuterBoneSurfaceOptions options;
  options.contours.threshold = 2.0;  // above every voxel of the mask
  EXPECT_THROW(
      {
        try {
          outerBoneSurface(shell.volume, options);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("no bone above the threshold 2"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
  options.contours.threshold = kMaskThreshold;
  options.spline.maximumDeviationMm = -1.0;
  EXPECT_THROW(outerBoneSurface(shell.volume, options), Error);
  options.spline.maximumDeviationMm = 1.0;
  options.pointsPerSpline = 4;
  EXPECT_THROW(outerBoneSurface(shell.volume, options), Error);
  options.pointsPerSpline = 100;
  options.lowestMm = 500.0;  // above the volume
  EXPECT_THROW(outerBoneSurface(shell.volume, options), Error);
}

}  // namespace
}  // namespace calvaria
