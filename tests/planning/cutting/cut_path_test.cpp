// Cuts along paths drawn on the bone: a closed path lifts a bone flap out of a skull-like shell, an
// open one leaves a groove, bad paths are refused with a reason, and random paths on the bundled
// skull always give watertight, outward segments whose volumes and the kerf's add up to the skull's
// within 0.1 % (the kerf measured independently, as the bone inside the saw's solid). Volumes in mm³,
// lengths in mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_boolean.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

// Points on a circle of the given radius about the axis, on the outer sphere of radius r.
CutPath circleOnSphere(double sphereRadius, double halfAngleDegrees, int count, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  const Eigen::Vector3d y = z.cross(x);
  const double a = halfAngleDegrees * std::numbers::pi / 180.0;
  CutPath path;
  path.closed = true;
  for (int k = 0; k < count; ++k) {
    const double t = 2.0 * std::numbers::pi * k / count;
    path.points.push_back(sphereRadius * (std::cos(a) * z + std::sin(a) * (std::cos(t) * x + std::sin(t) * y)));
  }
  return path;
}

double volumeOf(const std::vector<TriMesh>& meshes) {
  double sum = 0.0;
  for (const TriMesh& m : meshes) sum += signedVolume(m);
  return sum;
}

TEST(CutPath, AClosedPathOnAShellLiftsOutABoneFlapAsWideAsTheCircleLessHalfTheKerf) {
  // Outer table 80 mm, inner 74 mm, a circle 30° from the pole: a flap like a craniotomy's.
  const TriMesh shell = testing::sphericalShell(80.0, 74.0, 96, 192);
  const Eigen::Vector3d axis(0.2, -0.1, 1.0);
  const CutPath path = circleOnSphere(80.0, 30.0, 24, axis);
  BoneCutOptions options;
  options.kerfMm = 1.5;
  const BoneCut cut = cutBone(shell, {}, std::vector<CutPath>{path}, options);
  ASSERT_EQ(cut.segments.size(), 2u);
  for (const TriMesh& segment : cut.segments) {
    EXPECT_TRUE(isWatertight(segment));
    EXPECT_EQ(selfIntersectingFacePairs(segment), 0u);
  }
  const double shellVolume = signedVolume(shell);
  EXPECT_NEAR(volumeOf(cut.segments) + cut.kerfVolume, shellVolume, 1e-6 * shellVolume);
  // The flap is the smaller segment; the saw cuts along the normal, so the flap's rim is a cone of
  // half angle 30° less half the kerf: no flap point lies farther than that from the axis's line
  // (measured on the outer table: 80·sin 30° − 0.75 = 39.25 mm; the 24-gon's chords lie inside).
  const TriMesh& flap = cut.segments[1];
  const Eigen::Vector3d z = axis.normalized();
  double widest = 0.0;
  for (Eigen::Index v = 0; v < flap.V.rows(); ++v) {
    const Eigen::Vector3d p = flap.V.row(v);
    const double along = p.dot(z);
    // Angular distance from the axis, as a distance on the outer sphere.
    widest = std::max(widest, std::atan2((p - along * z).norm(), along) * 80.0);
  }
  const double rimArc = 30.0 * std::numbers::pi / 180.0 * 80.0 - 0.75 * 80.0 / 77.0;
  EXPECT_NEAR(widest, rimArc, 0.35);
  // The kerf: 1.5 mm wide, 6 mm of bone deep, around a circle of about 2π·77·sin 30° = 242 mm.
  const double expectedKerf = 1.5 * 6.0 * 2.0 * std::numbers::pi * 77.0 * 0.5;
  EXPECT_NEAR(cut.kerfVolume, expectedKerf, 0.05 * expectedKerf);
}

TEST(CutPath, AnOpenPathLeavesOneSegmentWithAGroove) {
  const TriMesh shell = testing::sphericalShell(80.0, 74.0, 64, 128);
  CutPath path = circleOnSphere(80.0, 25.0, 24, Eigen::Vector3d::UnitZ());
  path.closed = false;
  path.points.resize(10);  // 150° of the circle
  BoneCutOptions options;
  options.kerfMm = 1.0;
  const BoneCut cut = cutBone(shell, {}, std::vector<CutPath>{path}, options);
  ASSERT_EQ(cut.segments.size(), 1u);
  EXPECT_TRUE(isWatertight(cut.segments[0]));
  EXPECT_GT(cut.kerfVolume, 100.0);
  EXPECT_NEAR(cut.volumes[0] + cut.kerfVolume, signedVolume(shell), 1e-6 * signedVolume(shell));
}

TEST(CutPath, PlanesAndAPathTogetherCutEveryPiece) {
  const TriMesh shell = testing::sphericalShell(80.0, 74.0, 64, 128);
  // The plane halves the shell left from right; the circle about the pole crosses both halves.
  const std::vector<Plane> planes{{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}};
  BoneCutOptions options;
  options.kerfMm = 1.0;
  const BoneCut cut = cutBone(shell, planes, std::vector<CutPath>{circleOnSphere(80.0, 30.0, 24, Eigen::Vector3d::UnitZ())}, options);
  ASSERT_EQ(cut.segments.size(), 4u);
  for (const TriMesh& segment : cut.segments) EXPECT_TRUE(isWatertight(segment));
  EXPECT_NEAR(volumeOf(cut.segments) + cut.kerfVolume, signedVolume(shell), 1e-6 * signedVolume(shell));
}

TEST(CutPath, UnusablePathsAreRefusedWithTheReason) {
  const TriMesh shell = testing::sphericalShell(80.0, 74.0, 32, 64);
  const SurfaceIndex bone(shell);
  const auto refusal = [&](const CutPath& path, double kerf = 1.0) {
    try {
      sawKerfAlongPath(bone, path, kerf);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  CutPath single;
  single.points = {Eigen::Vector3d(0, 0, 80)};
  EXPECT_NE(refusal(single).find("at least two points"), std::string::npos) << refusal(single);
  CutPath notANumber = circleOnSphere(80.0, 20.0, 8, Eigen::Vector3d::UnitZ());
  notANumber.points[3].y() = std::nan("");
  EXPECT_NE(refusal(notANumber).find("point 4 has a non-finite coordinate"), std::string::npos) << refusal(notANumber);
  CutPath offBone = circleOnSphere(80.0, 20.0, 8, Eigen::Vector3d::UnitZ());
  offBone.points[2] *= 1.2;
  EXPECT_NE(refusal(offBone).find("point 3"), std::string::npos) << refusal(offBone);
  EXPECT_NE(refusal(offBone).find("off the bone"), std::string::npos) << refusal(offBone);
  // A figure eight crosses itself.
  CutPath eight;
  eight.closed = true;
  for (int k = 0; k < 32; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 32;
    const Eigen::Vector3d p(30.0 * std::sin(t), 15.0 * std::sin(2 * t), 0.0);
    eight.points.push_back(Eigen::Vector3d(p.x(), p.y(), std::sqrt(80.0 * 80.0 - p.squaredNorm())));
  }
  EXPECT_NE(refusal(eight).find("crosses itself"), std::string::npos) << refusal(eight);
  // A hairpin turn.
  CutPath hairpin;
  hairpin.points = {Eigen::Vector3d(0, 0, 80), Eigen::Vector3d(20, 0, 77.46), Eigen::Vector3d(0, 1, 80)};
  EXPECT_NE(refusal(hairpin).find("turns by more than"), std::string::npos) << refusal(hairpin);
  EXPECT_NE(refusal(circleOnSphere(80.0, 20.0, 8, Eigen::Vector3d::UnitZ()), 0.0).find("kerf"), std::string::npos);
}

// A random path on the skull's outer surface: a closed loop (an ellipse with a wobble, 8–35 mm
// across, in the tangent plane at the point a ray from a random direction meets first, each point
// moved onto the surface) or an open arc of one.
CutPath randomPath(const SurfaceIndex& bone, std::mt19937& random, bool closed) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), symmetric(-1.0, 1.0);
  const BoundingBox box = boundingBox(bone.mesh());
  const Eigen::Vector3d middle = 0.5 * (box.min + box.max);
  std::optional<SurfaceHit> hit;
  while (!hit) {
    const Eigen::Vector3d towards = Eigen::Vector3d(symmetric(random), symmetric(random), symmetric(random)).normalized();
    hit = bone.firstHit(middle + 400.0 * towards, -towards);
  }
  const Eigen::Vector3d n = hit->normal;
  const Eigen::Vector3d x = n.unitOrthogonal();
  const Eigen::Vector3d y = n.cross(x);
  const double a = 8.0 + 27.0 * unit(random), b = a * (0.5 + 0.5 * unit(random));
  const double phase = 2.0 * std::numbers::pi * unit(random), wobble = 0.1 * unit(random);
  const int count = closed ? 16 : 8;
  const double sweep = closed ? 2.0 * std::numbers::pi : std::numbers::pi * (0.3 + unit(random));
  CutPath path;
  path.closed = closed;
  for (int k = 0; k < count; ++k) {
    const double t = phase + sweep * k / (closed ? count : count - 1);
    const double r = 1.0 + wobble * std::sin(3.0 * t);
    path.points.push_back(bone.closestPoint(hit->point + r * (a * std::cos(t) * x + b * std::sin(t) * y))->point);
  }
  return path;
}

// The robustness the tools rely on: a thousand random paths anywhere on the outer surface of the
// bundled CT skull (meshed to 40,000 triangles, outer and inner table, tests/data/SOURCE.md), closed
// and open, kerf 0.5–2 mm. Every result watertight and outward; segments + kerf = skull within
// 0.1 %, the kerf being measured on its own as the bone inside the saw's solid. A path may be
// refused only for crossing itself or bending too tightly for a straight blade (random loops
// projected over the face, the orbits and the skull base do), never with a failed boolean; fewer
// than 30 % are.
TEST(CutPath, ThousandRandomPathsOnTheCtSkullAlwaysGiveWatertightSegmentsThatAddUp) {
  const TriMesh skull = readMesh(std::filesystem::path(CALVARIA_TEST_DATA) / "ct_skull_40k.stl");
  const SurfaceIndex bone(skull);
  const double skullVolume = signedVolume(skull);
  std::mt19937 random(2027);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int cuts = 0, refused = 0, failures = 0, separated = 0;
  const int trials = 1000;
  for (int trial = 0; trial < trials && failures <= 5; ++trial) {
    const CutPath path = randomPath(bone, random, trial % 3 != 0);
    const double kerfMm = 0.5 + 1.5 * unit(random);
    TriMesh kerf;
    try {
      kerf = sawKerfAlongPath(bone, path, kerfMm);
    } catch (const Error& error) {
      const std::string why = error.what();
      if (why.find("crosses itself") == std::string::npos && why.find("turns by more than") == std::string::npos) {
        ++failures;
        ADD_FAILURE() << "trial " << trial << " refused: " << why;
      }
      ++refused;
      continue;
    }
    const PieceCut cut = cutPieceByKerf(skull, kerf);
    ++cuts;
    separated += cut.parts.size() > 1 ? 1 : 0;
    bool good = !cut.parts.empty();
    for (const TriMesh& part : cut.parts) good = good && isWatertight(part) && signedVolume(part) > 0.0;
    const double kerfVolume = signedVolume(meshIntersection(skull, kerf));
    const double accounted = volumeOf(cut.parts) + kerfVolume;
    good = good && std::abs(accounted - skullVolume) < 1e-3 * skullVolume && std::abs(kerfVolume - cut.kerfVolume) < 1e-3 * skullVolume;
    if (!good) {
      ++failures;
      ADD_FAILURE() << "trial " << trial << ": " << cut.parts.size() << " segments, accounted " << accounted << " of " << skullVolume
                    << " mm³, kerf " << kerfVolume << " (the cut says " << cut.kerfVolume << ")";
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_LT(refused, trials * 3 / 10) << refused << " of " << trials << " random paths refused";
  EXPECT_GT(separated, cuts / 4) << "only " << separated << " of " << cuts << " cuts separated a piece";
  std::printf("%d paths cut (%d separated a piece), %d refused\n", cuts, separated, refused);
}

}  // namespace
}  // namespace calvaria
