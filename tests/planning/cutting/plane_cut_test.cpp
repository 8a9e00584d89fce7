// Plane cuts: the pieces are watertight and outward, their volumes add up to the original's (less the
// saw's kerf), the caps have the cut face's area, planes through vertices and grazing planes are
// handled, and 1,000 random planes through the bundled skull all give watertight segments whose
// volumes add up within 0.1 %. Volumes in mm³, areas in mm².
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

double totalVolume(const BoneCut& cut) {
  double sum = 0.0;
  for (const TriMesh& segment : cut.segments) sum += signedVolume(segment);
  return sum;
}

void expectAllWatertight(const BoneCut& cut) {
  for (std::size_t k = 0; k < cut.segments.size(); ++k) {
    EXPECT_TRUE(isWatertight(cut.segments[k])) << "segment " << k;
    EXPECT_GT(cut.volumes[k], 0.0) << "segment " << k << " is inside out";
  }
}

TEST(PlaneCut, ACubeCutAcrossGivesTwoClosedBoxesAndTheCapIsTheCrossSection) {
  const Plane plane{Eigen::Vector3d(5.0, 5.0, 3.0), Eigen::Vector3d::UnitZ()};
  const PlaneSplit split = splitByPlane(testing::cube(10.0), plane);
  EXPECT_TRUE(isWatertight(split.below));
  EXPECT_TRUE(isWatertight(split.above));
  EXPECT_NEAR(signedVolume(split.below), 300.0, 1e-9);
  EXPECT_NEAR(signedVolume(split.above), 700.0, 1e-9);
  EXPECT_NEAR(split.capArea, 100.0, 1e-9);
  EXPECT_EQ(split.planeShift, 0.0);
  EXPECT_EQ(selfIntersectingFacePairs(split.below), 0u);
  // Every point of the below side is at or under the plane.
  EXPECT_LE(split.below.V.col(2).maxCoeff(), 3.0 + 1e-12);
  EXPECT_GE(split.above.V.col(2).minCoeff(), 3.0 - 1e-12);
}

TEST(PlaneCut, ASkullShellCutThroughItsCentreIsCappedBetweenItsTwoTables) {
  // Outer table at 50 mm, inner at 44 mm: the cut face is the ring between two circles.
  const TriMesh shell = testing::sphericalShell(50.0, 44.0, 64, 128);
  const Plane plane{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, -0.2, 1.0).normalized()};
  const PlaneSplit split = splitByPlane(shell, plane);
  EXPECT_TRUE(isWatertight(split.below));
  EXPECT_TRUE(isWatertight(split.above));
  EXPECT_NEAR(signedVolume(split.below) + signedVolume(split.above), signedVolume(shell), 1e-6 * signedVolume(shell));
  // The faceted circles are a little inside the true ones: π(50² − 44²) = 1772 mm², within 1 %.
  EXPECT_NEAR(split.capArea, std::numbers::pi * (50.0 * 50.0 - 44.0 * 44.0), 0.01 * 1772.0);
  EXPECT_EQ(connectedComponents(split.below).count, 1);
}

TEST(PlaneCut, APlaneThroughVerticesIsMovedClearOfThemByLessThanAMicrometre) {
  // z = 5 passes through no vertex of the cube, but x = 10 lies on its face and z = 0 on its bottom.
  const PlaneSplit face = splitByPlane(testing::cube(10.0), Plane{Eigen::Vector3d(10.0, 0.0, 0.0), Eigen::Vector3d::UnitX()});
  EXPECT_NE(face.planeShift, 0.0);
  EXPECT_LT(std::abs(face.planeShift), 1e-6);
  EXPECT_NEAR(signedVolume(face.below) + signedVolume(face.above), 1000.0, 1e-6);
  // Cut through a diagonal of the cube's faces: the plane x = y holds four of its corners.
  const PlaneSplit diagonal = splitByPlane(testing::cube(10.0), Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, -1.0, 0.0).normalized()});
  EXPECT_TRUE(isWatertight(diagonal.below));
  EXPECT_TRUE(isWatertight(diagonal.above));
  EXPECT_NEAR(signedVolume(diagonal.below), 500.0, 1e-4);
  EXPECT_NEAR(diagonal.capArea, 100.0 * std::sqrt(2.0), 1e-4);
}

TEST(PlaneCut, SeveralPlanesCutEveryPieceAndTheKerfIsTakenOut) {
  const Eigen::Vector3d centre(5.0, 5.0, 5.0);
  const std::vector<Plane> planes{{centre, Eigen::Vector3d::UnitX()}, {centre, Eigen::Vector3d::UnitY()}, {centre, Eigen::Vector3d::UnitZ()}};
  const BoneCut eighths = cutBone(testing::cube(10.0), planes);
  ASSERT_EQ(eighths.segments.size(), 8u);
  expectAllWatertight(eighths);
  // The second and third planes pass through points the first made and are moved 0.1 µm off them:
  // 100 mm² × 0.1 µm = 1e-5 mm³.
  for (const double volume : eighths.volumes) EXPECT_NEAR(volume, 125.0, 2e-5);
  // A 1 mm saw through the middle takes out a 10 × 10 × 1 slab.
  BoneCutOptions saw;
  saw.kerfMm = 1.0;
  const BoneCut halves = cutBone(testing::cube(10.0), std::span(planes).first(1), {}, saw);
  ASSERT_EQ(halves.segments.size(), 2u);
  expectAllWatertight(halves);
  EXPECT_NEAR(halves.volumes[0], 450.0, 1e-9);
  EXPECT_NEAR(halves.volumes[1], 450.0, 1e-9);
  EXPECT_NEAR(halves.kerfVolume, 100.0, 1e-9);
  EXPECT_NEAR(halves.capArea, 100.0, 1e-9);
}

TEST(PlaneCut, APlaneThatGrazesOrMissesTheMeshLeavesItWhole) {
  const BoneCut missed = cutBone(testing::cube(10.0), std::vector<Plane>{{Eigen::Vector3d(0.0, 0.0, 20.0), Eigen::Vector3d::UnitZ()}});
  ASSERT_EQ(missed.segments.size(), 1u);
  EXPECT_NEAR(missed.volumes[0], 1000.0, 1e-9);
  // On the bottom face: the plane is moved a tenth of a micrometre, the sliver under it is dropped.
  const BoneCut grazed = cutBone(testing::cube(10.0), std::vector<Plane>{{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}});
  ASSERT_EQ(grazed.segments.size(), 1u);
  EXPECT_NEAR(grazed.volumes[0] + grazed.droppedVolume, 1000.0, 1e-9);
  EXPECT_LT(grazed.droppedVolume, 1e-3);
}

TEST(PlaneCut, MeshesThatAreNotClosedAndBadPlanesAreRefused) {
  EXPECT_THROW(splitByPlane(testing::openDisc(10.0), Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}), Error);
  EXPECT_THROW(splitByPlane(testing::cube(10.0), Plane{Eigen::Vector3d(std::nan(""), 0.0, 0.0), Eigen::Vector3d::UnitX()}), Error);
  EXPECT_THROW(splitByPlane(testing::cube(10.0), Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}), Error);
  BoneCutOptions negative;
  negative.kerfMm = -1.0;
  EXPECT_THROW(cutBone(testing::cube(10.0), std::vector<Plane>{}, {}, negative), Error);
}

// The robustness the tools rely on: random planes through the bundled skull (100,000 triangles),
// one to three at a time, with and without a kerf. Every segment watertight and outward; the
// volumes add up to the skull's within 0.1 % (less the kerf, which must be what the cap's area times
// the kerf says, within 5 %: the bone's cross-section changes over the blade's width).
TEST(PlaneCut, ThousandRandomPlanesThroughTheBundledSkullAlwaysGiveWatertightSegmentsThatAddUp) {
  const TriMesh skull = readMesh(std::filesystem::path(CALVARIA_ASSETS) / "meshes" / "skull.obj");
  const double skullVolume = signedVolume(skull);
  const BoundingBox box = boundingBox(skull);
  std::mt19937 random(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0), direction(-1.0, 1.0);
  int planesCut = 0, failures = 0;
  for (int trial = 0; planesCut < 1000; ++trial) {
    std::vector<Plane> planes(1 + trial % 3);
    for (Plane& plane : planes) {
      plane.point = box.min + (box.max - box.min).cwiseProduct(Eigen::Vector3d(unit(random), unit(random), unit(random)));
      plane.normal = Eigen::Vector3d(direction(random), direction(random), direction(random)).normalized();
    }
    planesCut += static_cast<int>(planes.size());
    BoneCutOptions options;
    options.kerfMm = trial % 2 == 0 ? 0.0 : 1.0;
    const BoneCut cut = cutBone(skull, planes, {}, options);
    bool good = !cut.segments.empty();
    for (const TriMesh& segment : cut.segments) good = good && isWatertight(segment) && signedVolume(segment) > 0.0;
    const double accounted = totalVolume(cut) + cut.droppedVolume + cut.kerfVolume;
    good = good && std::abs(accounted - skullVolume) < 1e-3 * skullVolume;
    if (options.kerfMm > 0.0 && cut.capArea > 100.0) good = good && std::abs(cut.kerfVolume - cut.capArea * options.kerfMm) < 0.05 * cut.capArea * options.kerfMm;
    if (!good) {
      ++failures;
      ADD_FAILURE() << "trial " << trial << ": " << cut.segments.size() << " segments, accounted " << accounted << " of " << skullVolume
                    << " mm³, kerf " << cut.kerfVolume << " for a cap of " << cut.capArea << " mm²";
    }
    if (failures > 5) break;
  }
}

}  // namespace
}  // namespace calvaria
