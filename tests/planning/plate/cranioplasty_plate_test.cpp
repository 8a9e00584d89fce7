// The cranioplasty plate on a skull-like sphere (radius 90 mm, the vault's) with a hole cut from it,
// its cap as the reconstruction across the defect: round and oval defects, in several poses. The
// plate's inside must follow the true surface (the sphere) over the defect and sit on the bone in the
// overlap, its border an overlap beyond the defect's, its volume the area times the thickness, and
// the solid closed and free of self-intersections. Tolerances in mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/grown_polygon.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

constexpr double kRadius = 90.0;
using testing::CutSphere;

CutSphere cutSphere(double a, double b, const Eigen::Vector3d& towards, const Eigen::Isometry3d& pose) {
  return testing::sphereWithDefect(kRadius, a, b, towards, pose);
}

struct Case {
  const char* name;
  double a, b;
  Eigen::Vector3d towards;
  Eigen::Isometry3d pose;
};

TEST(CranioplastyPlate, FollowsTheVaultOverRoundAndOvalDefectsInAnyPose) {
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized()));
  turned.translation() = Eigen::Vector3d(320.0, -40.0, 510.0);
  const std::vector<Case> cases = {
      {"round 25 mm, on top", 25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity()},
      {"oval 40 x 22 mm, parietal", 40.0, 22.0, Eigen::Vector3d(1.0, 0.2, 0.8), Eigen::Isometry3d::Identity()},
      {"round 30 mm, turned and moved", 30.0, 30.0, Eigen::Vector3d(-0.3, 1.0, 0.4), turned},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const CutSphere cut = cutSphere(c.a, c.b, c.towards, c.pose);
    const CranioplastyPlate plate = makePlate(cut.skull, cut.cap);
    const Eigen::Vector3d centre = c.pose.translation();
    // The inside on the sphere: everywhere within 0.05 mm on average, 0.15 mm at worst.
    double sum = 0.0, worst = 0.0;
    for (Eigen::Index v = 0; v < plate.inside.V.rows(); ++v) {
      const double off = std::abs((plate.inside.V.row(v).transpose() - centre).norm() - kRadius);
      sum += off, worst = std::max(worst, off);
    }
    const double mean = sum / double(plate.inside.V.rows());
    EXPECT_LT(mean, 0.05);
    EXPECT_LT(worst, 0.15);
    EXPECT_LE(plate.overlapGapMax, 0.1);
    // The border an overlap (10 mm, measured in the plane across the axis) beyond the defect's: on the
    // sphere, within a few tenths of a mm of 10 mm to 12 mm along the bone.
    for (const Eigen::Vector3d& p : plate.outline) {
      double nearest = 1e9;
      for (const Eigen::Vector3d& q : plate.defectOutline) nearest = std::min(nearest, (p - q).norm());
      EXPECT_GT(nearest, 9.5);
      EXPECT_LT(nearest, 12.5);
    }
    EXPECT_TRUE(isWatertight(plate.solid));
    EXPECT_EQ(selfIntersectingFacePairs(plate.solid), 0u);
    EXPECT_NEAR(plate.volume, plate.area * kPlateThicknessMm, 0.03 * plate.area * kPlateThicknessMm);
    // A sphere's curvature is 1/90 per mm. The sphere's 1.6 mm facets are a few microns off it, and
    // cross-validation on data this clean all but interpolates them: ripples of up to 2.5 times the
    // curvature, microns high.
    EXPECT_LT(plate.maxCurvature, 1.0 / kRadius * 2.5);
    EXPECT_LT(plate.borderSlopeChangeDegrees, 3.0);
    EXPECT_NEAR(plate.axis.dot(c.pose.linear() * c.towards.normalized()), 1.0, 0.02);
    std::printf("%s: inside to the vault %.3f mean, %.3f max; overlap gap %.3f mean, %.3f max; smoothing %.3g; fit %.3f; "
                "curvature %.4f/mm; slope change %.2f deg; %.0f mm2, %.0f mm3\n",
                c.name, mean, worst, plate.overlapGapMean, plate.overlapGapMax, plate.smoothing, plate.fitRms, plate.maxCurvature,
                plate.borderSlopeChangeDegrees, plate.area, plate.volume);
  }
}

// A vessel groove in the overlap (1 mm deep, 1 mm wide, 6 mm out from the defect, all the way round)
// and a reconstruction that meets the bone 0.4 mm low: the plate bends no tighter than the die's tool
// radius (it bridges the groove instead of pressing into it), lies on the bone beside the groove, and
// stays a clean solid.
TEST(CranioplastyPlate, BridgesAVesselGrooveAndBendsNoTighterThanTheTool) {
  CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  for (Eigen::Index v = 0; v < cut.skull.V.rows(); ++v) {
    const Eigen::Vector3d p = cut.skull.V.row(v).transpose();
    const double along = kRadius * std::acos(std::clamp(p.normalized().z(), -1.0, 1.0));
    const double depth = 1.0 * std::exp(-std::pow((along - 31.0) / 0.5, 2));
    cut.skull.V.row(v) = (p.normalized() * (kRadius - depth)).transpose();
  }
  for (Eigen::Index v = 0; v < cut.cap.V.rows(); ++v) cut.cap.V.row(v) *= (kRadius - 0.4) / kRadius;
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap);
  EXPECT_LE(plate.maxCurvature, 1.0 / kPlateTightestBendMm + 1e-9);
  EXPECT_TRUE(isWatertight(plate.solid));
  EXPECT_EQ(selfIntersectingFacePairs(plate.solid), 0u);
  // On the bone 2.5 mm and more from the groove's middle (a sheet bent at 3 mm radius needs about
  // that to come back up 0.2 mm), and 2 mm from the defect's rim: within 0.15 mm.
  double worst = 0.0, overGroove = 0.0;
  for (Eigen::Index v = 0; v < plate.inside.V.rows(); ++v) {
    const Eigen::Vector3d p = plate.inside.V.row(v).transpose();
    const double along = kRadius * std::acos(std::clamp(p.normalized().z(), -1.0, 1.0));
    if (along < 27.0) continue;
    if (std::abs(along - 31.0) < 0.2) overGroove = std::max(overGroove, kRadius - p.norm());
    if (std::abs(along - 31.0) > 2.5) worst = std::max(worst, std::abs(p.norm() - kRadius));
  }
  EXPECT_LT(worst, 0.15);
  EXPECT_LT(overGroove, 0.3);  // bridged: not pressed to the groove's 1 mm floor
  std::printf("groove: plate on the bone beside it within %.3f mm, %.3f mm into it (1 mm deep); curvature %.3f/mm; smoothing %.3g\n",
              worst, overGroove, plate.maxCurvature, plate.smoothing);
}

// Screw holes every 15 mm along the middle of the overlap and perforations every 8 mm over the
// defect: each a round hole through the solid (its volume less by the holes' cylinders), the solid
// still closed and clean, each screw hole on the bone 5 mm beyond the defect, each perforation over
// the defect; the die is still made from the drilled plate.
TEST(CranioplastyPlate, ScrewHolesAndPerforationsAreCutThrough) {
  const CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  PlateOptions options;
  options.screwSpacingMm = 15.0;
  options.perforationSpacingMm = 8.0;
  const CranioplastyPlate whole = makePlate(cut.skull, cut.cap);
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap, options);
  // The loop 5 mm beyond the defect (30 mm along the sphere, about 186 mm round): 12 holes.
  EXPECT_GE(plate.screwHoles.size(), 11u);
  EXPECT_LE(plate.screwHoles.size(), 13u);
  for (const PlateHole& hole : plate.screwHoles) {
    const double along = kRadius * std::acos(std::clamp(hole.centre.normalized().z(), -1.0, 1.0));
    EXPECT_NEAR(along, 30.0, 0.6);
    EXPECT_NEAR(hole.axis.dot(hole.centre.normalized()), 1.0, 1e-3);  // square to the plate
    EXPECT_NEAR(hole.diameterMm, kPlateScrewDiameterMm, 1e-12);
  }
  // Perforations on an 8 mm grid at least 4 mm inside the 25 mm defect: 21 mm round the top, about 21.
  EXPECT_GE(plate.perforations.size(), 15u);
  for (const PlateHole& hole : plate.perforations) EXPECT_LT(kRadius * std::acos(std::clamp(hole.centre.normalized().z(), -1.0, 1.0)), 21.5);
  EXPECT_TRUE(isWatertight(plate.solid));
  EXPECT_EQ(selfIntersectingFacePairs(plate.solid), 0u);
  double removed = 0.0;
  for (const PlateHole& hole : plate.screwHoles) removed += M_PI * std::pow(0.5 * hole.diameterMm, 2) * kPlateThicknessMm;
  for (const PlateHole& hole : plate.perforations) removed += M_PI * std::pow(0.5 * hole.diameterMm, 2) * kPlateThicknessMm;
  EXPECT_NEAR(whole.volume - plate.volume, removed, 0.05 * removed);
  DieOptions dieOptions;
  dieOptions.blankDiameterMm = 200.0;
  const HydroformingDie die = makeDie(plate.solid, dieOptions);
  EXPECT_TRUE(isWatertight(die.solid));
  std::printf("%zu screw holes, %zu perforations, %.1f mm3 removed (%.1f by the cylinders)\n", plate.screwHoles.size(), plate.perforations.size(),
              whole.volume - plate.volume, removed);
  PlateOptions bad;
  bad.screwSpacingMm = 2.0;
  EXPECT_THROW(makePlate(cut.skull, cut.cap, bad), Error);
}

// Screw holes picked one by one, on the bone of the overlap: drilled where they were picked, square
// to the plate; one over the defect, one beyond the plate's border, two on top of each other and a
// spacing given beside them are refused by name.
TEST(CranioplastyPlate, ScrewHolesPickedOneByOneAreDrilledWhereTheyWerePicked) {
  const CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  // On the bone 31 mm along the sphere from the defect's middle (6 mm beyond its 25 mm border), at
  // three bearings.
  const auto onBone = [](double alongMm, double bearingDegrees) {
    const double polar = alongMm / kRadius, bearing = bearingDegrees * M_PI / 180.0;
    return Eigen::Vector3d(kRadius * std::sin(polar) * std::cos(bearing), kRadius * std::sin(polar) * std::sin(bearing), kRadius * std::cos(polar));
  };
  PlateOptions options;
  options.screwPositions = {onBone(31.0, 0.0), onBone(31.0, 120.0), onBone(31.0, 240.0)};
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap, options);
  ASSERT_EQ(plate.screwHoles.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const PlateHole& hole = plate.screwHoles[k];
    // Seen down the press axis (z), the hole is where it was picked; its middle on the plate's inside.
    EXPECT_LT((hole.centre - options.screwPositions[k]).head<2>().norm(), 0.05) << k;
    EXPECT_NEAR(hole.centre.norm(), kRadius, 0.15) << k;
    EXPECT_NEAR(hole.axis.dot(hole.centre.normalized()), 1.0, 1e-3) << k;
  }
  EXPECT_TRUE(isWatertight(plate.solid));
  EXPECT_EQ(selfIntersectingFacePairs(plate.solid), 0u);
  const auto refusedWith = [&](const std::vector<Eigen::Vector3d>& positions, const std::string& phrase, bool withSpacing = false) {
    PlateOptions bad;
    bad.screwPositions = positions;
    if (withSpacing) bad.screwSpacingMm = 12.0;
    try {
      makePlate(cut.skull, cut.cap, bad);
      ADD_FAILURE() << "not refused: " << phrase;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
    }
  };
  refusedWith({onBone(31.0, 0.0), onBone(20.0, 90.0)}, "screw hole 2 at");           // over the defect
  refusedWith({onBone(34.8, 0.0)}, "is not on the overlap");                          // beyond the 10 mm overlap's border less its clearance
  refusedWith({onBone(31.0, 0.0), onBone(31.0, 1.0)}, "screw holes 1 and 2 are closer");  // 1.6 mm apart
  refusedWith({onBone(31.0, 0.0)}, "cannot be given together", true);
}

// The overlap 4 mm toward anterior (on the vault's top the drawing's up), 10 mm elsewhere: the
// outline 4 mm beyond the defect in front, 10 mm behind and at the sides, blending between; screw
// holes follow the middle of it. Two overlaps for one side are refused.
TEST(CranioplastyPlate, AnOverlapGivenForOneSideNarrowsItThere) {
  const CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  PlateOptions options;
  options.sideOverlaps = {{PatientSide::Anterior, 4.0}};
  options.screwSpacingMm = 10.0;
  options.screwDiameterMm = 1.6;
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap, options);
  // Along the sphere from the defect's rim (25 mm from the top, as the cut's faces lie, within 1 mm).
  const auto beyondRim = [](const Eigen::Vector3d& p) { return kRadius * std::acos(std::clamp(p.normalized().z(), -1.0, 1.0)) - 25.0; };
  double front = 0.0, back = 0.0, side = 0.0;
  for (const Eigen::Vector3d& p : plate.outline) {
    const Eigen::Vector2d d = Eigen::Vector2d(p.x(), p.y()).normalized();
    if (d.dot(-Eigen::Vector2d::UnitY()) > 0.99) front = std::max(front, beyondRim(p));
    if (d.dot(Eigen::Vector2d::UnitY()) > 0.99) back = std::max(back, beyondRim(p));
    if (std::abs(d.x()) > 0.99) side = std::max(side, beyondRim(p));
  }
  EXPECT_NEAR(front, 4.0, 1.0);
  EXPECT_NEAR(back, 10.0, 1.0);
  EXPECT_NEAR(side, 10.0, 1.0);
  EXPECT_GT(back - front, 5.5);
  for (const PlateHole& hole : plate.screwHoles) {
    const Eigen::Vector2d d = Eigen::Vector2d(hole.centre.x(), hole.centre.y()).normalized();
    if (d.dot(-Eigen::Vector2d::UnitY()) > 0.99) {
      EXPECT_NEAR(beyondRim(hole.centre), 2.0, 1.0);
    }
  }
  EXPECT_TRUE(isWatertight(plate.solid));
  PlateOptions twice = options;
  twice.sideOverlaps.push_back({PatientSide::Anterior, 6.0});
  EXPECT_THROW(makePlate(cut.skull, cut.cap, twice), Error);
  PlateOptions tooNarrowForTheScrews = options;
  tooNarrowForTheScrews.sideOverlaps = {{PatientSide::Anterior, 1.5}};
  EXPECT_THROW(checkPlateOptions(tooNarrowForTheScrews), Error);
}

// The bone ends 5 mm in front of the defect (as over an orbit): the 10 mm overlap runs off it there,
// and the refusal names the side (anterior, the vault's -y); with the overlap 3 mm toward anterior
// the plate is made, on the bone.
TEST(CranioplastyPlate, AnOverlapOffTheBoneNamesTheSideToNarrow) {
  const CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  std::vector<bool> kept(std::size_t(cut.skull.F.rows()));
  for (Eigen::Index f = 0; f < cut.skull.F.rows(); ++f) kept[std::size_t(f)] = faceCentroid(cut.skull, f).y() > -30.0;
  const TriMesh skull = keptFaces(cut.skull, kept);
  try {
    makePlate(skull, cut.cap);
    ADD_FAILURE() << "the overlap off the bone was not refused";
  } catch (const PlateOverlapOffBone& offBone) {
    EXPECT_EQ(offBone.side(), PatientSide::Anterior) << offBone.what();
    EXPECT_LT(offBone.where().y(), -29.0);
    EXPECT_NE(std::string(offBone.what()).find("toward anterior"), std::string::npos) << offBone.what();
  }
  PlateOptions options;
  options.sideOverlaps = {{PatientSide::Anterior, 3.0}};
  const CranioplastyPlate plate = makePlate(skull, cut.cap, options);
  EXPECT_LT(plate.overlapGapMax, 0.05);
}

// An outline drawn on the bone round the 25 mm defect, 33 mm from the top along the bone toward the
// sides and 38 mm toward front and back (an oval, 36 points): the plate's border is that curve seen
// down the press axis, the overlap made 8-13 mm. An outline point off the bone, one inside the defect
// and one that crosses itself are refused by name.
TEST(CranioplastyPlate, AGivenOutlineBoundsThePlate) {
  const CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  const auto onSphere = [](double alongX, double alongY, double angle) {
    const double along = std::hypot(alongX * std::cos(angle), alongY * std::sin(angle));
    const Eigen::Vector2d towards(alongX * std::cos(angle), alongY * std::sin(angle));
    const Eigen::Vector2d unit = towards / towards.norm();
    return Eigen::Vector3d(kRadius * std::sin(along / kRadius) * unit.x(), kRadius * std::sin(along / kRadius) * unit.y(),
                           kRadius * std::cos(along / kRadius));
  };
  PlateOptions options;
  for (int k = 0; k < 36; ++k) options.outline.push_back(onSphere(33.0, 38.0, 2.0 * M_PI * k / 36.0));
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap, options);
  // Every border point on the polygon of the given points, seen down the axis (z).
  std::vector<Eigen::Vector2d> given;
  for (const Eigen::Vector3d& p : options.outline) given.emplace_back(p.x(), p.y());
  for (const Eigen::Vector3d& p : plate.outline) EXPECT_NEAR(signedDistanceToPolygon(given, Eigen::Vector2d(p.x(), p.y())), 0.0, 0.05);
  EXPECT_NEAR(plate.overlapMinMm, 33.0 - 25.0, 1.2);
  EXPECT_NEAR(plate.overlapMaxMm, 38.0 - 25.0, 1.2);
  EXPECT_LT(plate.overlapGapMax, 0.05);
  EXPECT_TRUE(isWatertight(plate.solid));

  const auto refused = [&](const PlateOptions& bad, const std::string& phrase) {
    try {
      makePlate(cut.skull, cut.cap, bad);
      ADD_FAILURE() << "not refused: " << phrase;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
    }
  };
  PlateOptions off = options;
  off.outline[5] *= 1.05;  // 4.5 mm above the bone
  refused(off, "outline point 6");
  PlateOptions across;  // the points on the bone, but from 60° round to 300° only: the chord crosses the defect
  for (int k = 6; k <= 30; ++k) across.outline.push_back(onSphere(33.0, 38.0, 2.0 * M_PI * k / 36.0));
  refused(across, "does not enclose the defect");
  PlateOptions crossed = options;
  std::swap(crossed.outline[3], crossed.outline[20]);
  refused(crossed, "crosses itself");
}

TEST(CranioplastyPlate, ThicknessIsTheAskedOne) {
  const CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  PlateOptions options;
  options.thicknessMm = 0.7;
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap, options);
  // The outside's vertices 0.7 mm outside the sphere (the inside's copy moved out of the head).
  int outside = 0;
  for (Eigen::Index v = 0; v < plate.solid.V.rows(); ++v) {
    const double r = plate.solid.V.row(v).norm();
    if (r > kRadius + 0.35) {
      EXPECT_NEAR(r, kRadius + 0.7, 0.05);
      ++outside;
    }
  }
  EXPECT_EQ(outside, plate.inside.V.rows());
  EXPECT_NEAR(plate.thicknessMean, 0.7, 0.01);
  EXPECT_LT(plate.thicknessSd, 0.01);
}

TEST(CranioplastyPlate, BadInputIsRefusedByName) {
  const CutSphere cut = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  const auto refused = [&](const TriMesh& skull, const TriMesh& defect, const PlateOptions& options, const std::string& phrase) {
    try {
      makePlate(skull, defect, options);
      ADD_FAILURE() << "not refused: " << phrase;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
    }
  };
  PlateOptions options;
  options.overlapMm = 0.0;
  refused(cut.skull, cut.cap, options, "overlap must be more than 0");
  options = {};
  options.thicknessMm = 5.0;
  refused(cut.skull, cut.cap, options, "outside 0.1-3 mm");
  refused(cut.skull, sphereMesh(Eigen::Vector3d::Zero(), 10.0, 10, 20), {}, "has no border");
  // Only a 6 mm ring of bone round the defect: a 10 mm overlap runs off it.
  const CutSphere narrow = cutSphere(25.0, 25.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  std::vector<bool> ring(std::size_t(narrow.skull.F.rows()));
  for (Eigen::Index f = 0; f < narrow.skull.F.rows(); ++f) ring[std::size_t(f)] = faceCentroid(narrow.skull, f).normalized().z() > std::cos(31.0 / kRadius);
  refused(keptFaces(narrow.skull, ring), narrow.cap, {}, "runs off the bone");
  // A defect 76 mm from its axis across (90.5 mm along the bone) with a 13 mm overlap: the region's
  // rim, 86.9-89 mm from the axis, is steeper than 75 degrees to it (81 at the edge).
  const CutSphere huge = cutSphere(90.5, 90.5, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  options = {};
  options.overlapMm = 13.0;
  refused(huge.skull, huge.cap, options, "no height field");
}

}  // namespace
}  // namespace calvaria
