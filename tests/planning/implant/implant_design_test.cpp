// Implant design end to end on skull-like shells whose missing bone is known exactly and on the CT
// skull, and each step (markers, smoothing, triangulation, solid) on its own. Tolerances are in mm.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/implant/marker_smoothing.hpp"
#include "calvaria/planning/implant/marker_triangulation.hpp"
#include "calvaria/planning/implant/symmetry_plane.hpp"
#include "calvaria/planning/implant/solid_comparison.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

const TriMesh& egg() {
  static const TriMesh mesh = testing::eggSkull();
  return mesh;
}

struct Case {
  DefectResult defect;
  DefectSpec spec;
};

const Case& leftDefect() {
  static const Case c = [] {
    Case made;
    made.spec.centre = Eigen::Vector3d(54.2, 10.0, 40.0);  // on the outer surface, left side, above the equator
    made.spec.radius = 22.0;
    made.defect = makeDefect(egg(), made.spec);
    return made;
  }();
  return c;
}

TEST(ImplantDesign, MirroredImplantRestoresAOneSidedDefect) {
  const Case& c = leftDefect();
  ImplantDesignOptions options;
  options.defectCentre = c.spec.centre;
  const ImplantDesign design = designImplant(c.defect.defective, options);
  EXPECT_EQ(design.referenceMethod, ReferenceMethod::Mirror);
  EXPECT_TRUE(isWatertight(design.solid.mesh));
  EXPECT_NEAR(design.defectRadius, 22.0, 1.0);
  // Against the removed bone: the outside within 0.3 mm on average, 0.8 mm at the 95th percentile.
  const SurfaceDeviation deviation = surfaceDeviation(design.solid.outerSurface, outerFacesAlong(c.defect.piece, design.patch));
  EXPECT_LT(deviation.mean, 0.3);
  EXPECT_LT(deviation.hd95, 0.8);
  EXPECT_GT(diceOfSolids(design.solid.mesh, c.defect.piece, 0.5), 0.9);
  EXPECT_NEAR(design.solid.volume, c.defect.removedVolume, 0.08 * c.defect.removedVolume);
  EXPECT_LT(design.borderDistanceMax, 0.5);
  EXPECT_GT(design.solid.thicknessMin, 5.0);  // the bone is 7 mm thick; the border wall is slanted a little
}

// What the implant preview relies on: the defect as an earlier design located it, given back with
// the same markers, gives the very same implant as searching for it again.
TEST(ImplantDesign, TheDefectLocatedBeforeGivesTheSameImplantWithoutASearch) {
  const Case& c = leftDefect();
  ImplantDesignOptions options;
  options.defectCentre = c.spec.centre;
  const ImplantDesign first = designImplant(c.defect.defective, options);
  options.markers = first.markers;
  const ImplantDesign searched = designImplant(c.defect.defective, options);
  options.located = LocatedDefect{first.patch, first.defectRadius, first.borderGuide};
  const ImplantDesign reused = designImplant(c.defect.defective, options);
  ASSERT_EQ(reused.solid.mesh.V.rows(), searched.solid.mesh.V.rows());
  ASSERT_EQ(reused.solid.mesh.F, searched.solid.mesh.F);
  EXPECT_LT((reused.solid.mesh.V - searched.solid.mesh.V).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR((reused.patch.centre - first.patch.centre).norm(), 0.0, 1e-12);
}

TEST(ImplantDesign, FindsAOneSidedDefectWithoutBeingTold) {
  const Case& c = leftDefect();
  const ImplantDesign design = designImplant(c.defect.defective);
  ASSERT_TRUE(design.found.has_value());
  // An opening of the vault that the mirror image shows the bone of.
  EXPECT_EQ(design.found->evidence, "opening and mirror");
  ImplantDesignOptions told;
  told.defectCentre = c.spec.centre;
  // The same patch as when the centre is given: both end on the centroid of the defect border.
  EXPECT_LT((design.patch.centre - designImplant(c.defect.defective, told).patch.centre).norm(), 0.5);
  EXPECT_EQ(design.referenceMethod, ReferenceMethod::Mirror);
}

TEST(ImplantDesign, SphereImplantRestoresAMidlineDefectOfASphericalSkull) {
  const TriMesh shell = testing::sphericalShell(80.0, 73.0);
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(0.0, 20.0, std::sqrt(80.0 * 80.0 - 400.0));  // on the midline x = 0
  spec.radius = 30.0;
  const DefectResult defect = makeDefect(shell, spec);
  ImplantDesignOptions options;
  options.defectCentre = spec.centre;
  options.symmetryPlane = Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  const ImplantDesign design = designImplant(defect.defective, options);
  EXPECT_EQ(design.referenceMethod, ReferenceMethod::Sphere);  // the defect straddles the plane
  ASSERT_TRUE(design.referenceBendAtCentre.has_value());
  EXPECT_LT(std::abs(*design.referenceBendAtCentre), 0.2);  // the ring's sphere is the skull: nothing to bend
  EXPECT_NEAR(design.medianBoneThickness, 7.0, 0.3);
  const TriMesh truth = outerFacesAlong(defect.piece, design.patch);
  const SurfaceDeviation deviation = surfaceDeviation(design.solid.outerSurface, truth);
  // Equation (1) pulls markers on a convex surface inward, about x²/(4R) = 0.11 mm per iteration at
  // x = 6 mm on this 80 mm sphere; two iterations by default.
  EXPECT_LT(deviation.mean, 0.3);
  EXPECT_LT(deviation.hd95, 0.5);
  EXPECT_GT(diceOfSolids(design.solid.mesh, defect.piece, 0.5), 0.9);
  options.smoothing.iterations = 0;  // the template itself is exact here
  EXPECT_LT(surfaceDeviation(designImplant(defect.defective, options).solid.outerSurface, truth).mean, 0.1);
}

// The sphere template bent onto the bone next to the defect, and the fitted sphere alone: on the top
// of the egg, flatter across (70 mm) than along (95/85 mm), the ring's sphere lies off the bone next
// to the defect, and the bend that carries it there is what the design reports.
TEST(ImplantDesign, TheSphereTemplateIsBentOntoTheBoneNextToTheDefectOrLeftPlain) {
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(0.0, 0.0, 75.0);  // the top of the egg, on its plane of symmetry
  spec.radius = 25.0;
  const DefectResult defect = makeDefect(egg(), spec);
  ImplantDesignOptions options;
  options.defectCentre = spec.centre;
  options.referenceMethod = ReferenceMethod::Sphere;
  const ImplantDesign bent = designImplant(defect.defective, options);
  options.bendSphereToRing = false;
  const ImplantDesign plain = designImplant(defect.defective, options);
  ASSERT_TRUE(bent.referenceBendAtCentre.has_value());
  EXPECT_FALSE(plain.referenceBendAtCentre.has_value());
  // The reported bend is the step between the two templates at the defect's centre, along the axis.
  auto templateHeight = [](const ImplantDesign& design) {
    const SurfaceIndex index(design.referenceMesh);
    const auto hit = index.firstHit(design.patch.centre + 50.0 * design.patch.axis, -design.patch.axis);
    EXPECT_TRUE(hit.has_value());
    return hit ? design.patch.height(hit->point) : 0.0;
  };
  ASSERT_LT((bent.patch.centre - plain.patch.centre).norm(), 1e-9);
  EXPECT_GT(std::abs(*bent.referenceBendAtCentre), 0.2);  // measured -0.44: there is a bend to report
  EXPECT_NEAR(templateHeight(bent) - templateHeight(plain), *bent.referenceBendAtCentre, 0.05);
  // Both restore the missing bone (measured: mean 0.24 mm bent, 0.16 plain; HD95 0.39 and 0.35).
  const TriMesh truth = outerFacesAlong(defect.piece, bent.patch);
  for (const ImplantDesign* design : {&bent, &plain}) {
    const SurfaceDeviation deviation = surfaceDeviation(design->solid.outerSurface, truth);
    EXPECT_LT(deviation.mean, 0.4);
    EXPECT_LT(deviation.hd95, 0.6);
    EXPECT_TRUE(isWatertight(design->solid.mesh));
  }
}

// A trephine cut along the axis has its inner table right under the outer border, not inside it:
// the inside follows the bone there, not the template's own inner table (here a template 3 mm thick
// on bone 7 mm thick).
TEST(ImplantDesign, TheInsideMeetsTheInnerTableUnderASteepCutWall) {
  const TriMesh shell = testing::sphericalShell(80.0, 73.0);
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(0.0, 0.0, 80.0);
  spec.radius = 30.0;
  const DefectResult defect = makeDefect(shell, spec);
  ImplantDesignOptions options;
  options.defectCentre = spec.centre;
  options.symmetryPlane = Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  options.referenceMethod = ReferenceMethod::Mesh;
  options.referenceMesh = testing::sphericalShell(80.0, 77.0);
  const ImplantDesign design = designImplant(defect.defective, options);
  // 7 mm of bone everywhere (with the template's inner table at the border the implant was 3.3 mm
  // thick at its thinnest and 16 % short of the removed volume). At the border the side wall runs
  // along the cut, parallel to the axis, through bone tilted 22° to it: 7 / cos 22° = 7.55 mm there.
  EXPECT_GT(design.solid.thicknessMin, 6.5);
  EXPECT_LT(design.solid.thicknessMax, 7.7);
  EXPECT_NEAR(design.solid.volume, defect.removedVolume, 0.05 * defect.removedVolume);
  EXPECT_GT(diceOfSolids(design.solid.mesh, defect.piece, 0.5), 0.9);
}

// The CT skull (stair-stepped, partial base) with a craniectomy cut where a ray from the skull's
// middle along `direction` leaves the bone, as bench/implant_accuracy cuts its defects.
Case ctCraniectomy(const Eigen::Vector3d& direction, double radius) {
  const TriMesh skull = readMesh(std::filesystem::path(CALVARIA_TEST_DATA) / "ct_skull_40k.stl");
  const BoundingBox box = boundingBox(skull);
  const std::vector<SurfaceHit> hits = SurfaceIndex(skull).allHits(0.5 * (box.min + box.max), direction.normalized());
  if (hits.empty()) throw Error("test: no bone along the direction of the craniectomy");
  Case made;
  made.spec.centre = hits.back().point;
  made.spec.radius = radius;
  made.spec.cylinderHalfLength = 12.0 + radius * radius / 180.0 + 10.0;  // through the bone at the rim
  made.defect = makeDefect(skull, made.spec);
  return made;
}

// The 45 mm fronto-orbital defect opens into the orbit and the temporal fossa (a known limit): found
// without help it is refused, and the message names every defect the search saw, with its centre,
// so that the user can give one; the likeliest is where it was cut.
TEST(ImplantDesign, ADefectThatCannotBeDesignedForNamesWhatTheSearchSaw) {
  const Case c = ctCraniectomy(Eigen::Vector3d(-0.45, -0.9, -0.05), 45.0);
  std::string message;
  try {
    designImplant(c.defect.defective);
  } catch (const Error& error) {
    message = error.what();
  }
  ASSERT_NE(message.find("no defect it saw could be designed for"), std::string::npos) << message;
  ASSERT_NE(message.find("; it saw: ("), std::string::npos) << message;
  ASSERT_NE(message.find("--defect-center"), std::string::npos) << message;
  SymmetryPlaneOptions planeOptions;
  const Plane plane = estimateSymmetryPlane(c.defect.defective, planeOptions).plane;
  const std::vector<FoundDefect> seen = findDefectCandidates(SurfaceIndex(c.defect.defective), plane);
  ASSERT_FALSE(seen.empty());
  // The likeliest lies near where it was cut (measured: 21.5 mm, the opening reaching into the orbit
  // pulls it down), and is named first.
  EXPECT_LT((seen.front().centre - c.spec.centre).norm(), 25.0);
  EXPECT_NE(message.find(describeCandidates(seen).substr(0, 20)), std::string::npos) << message;
}

TEST(ImplantDesign, LargeOccipitalDefectOfTheCtSkullMeetsTheMidlineTargets) {
  // Over the occipital midline: toward the back and a little up.
  const Case c = ctCraniectomy(Eigen::Vector3d(0.0, 1.0, 0.15), 45.0);
  const DefectResult& defect = c.defect;
  ImplantDesignOptions options;
  options.defectCentre = c.spec.centre;
  const ImplantDesign design = designImplant(defect.defective, options);
  EXPECT_EQ(design.referenceMethod, ReferenceMethod::Sphere);
  const SurfaceDeviation deviation = surfaceDeviation(design.solid.outerSurface, outerFacesAlong(defect.piece, design.patch));
  // The targets for a midline defect with the sphere template: mean within 1.5 mm, Dice over
  // 0.85 (measured: 0.62 mm, HD95 1.58 mm, Dice 0.900; 0.864 with the inside edge on the template's
  // inner table under the steep cut wall).
  EXPECT_LT(deviation.mean, 1.5);
  EXPECT_LT(deviation.hd95, 2.0);
  EXPECT_GT(diceOfSolids(design.solid.mesh, defect.piece, 0.5), 0.85);
}

TEST(ImplantDesign, FindsALargeBifrontalDefectOfTheCtSkullWithoutBeingTold) {
  // A 45 mm craniectomy across the forehead lets more rays out of the skull than the foramen magnum,
  // the orbits, the nose and the missing base together: the search must still tell which way the
  // base lies, and find the defect, not the foramen magnum.
  const Case c = ctCraniectomy(Eigen::Vector3d(0.0, -0.8, 0.6), 45.0);
  const DefectSpec& spec = c.spec;
  const ImplantDesign design = designImplant(c.defect.defective);
  ASSERT_TRUE(design.found.has_value());
  EXPECT_EQ(design.found->evidence, "opening");
  // Found within 12 mm of where it was cut, and centred on its border from there (measured: 10.3 and
  // 1.9 mm; with each opening weighed by its rays the search took the foramen magnum for the defect).
  EXPECT_LT((design.found->centre - spec.centre).norm(), 12.0);
  EXPECT_LT((design.patch.centre - spec.centre).norm(), 10.0);
  EXPECT_EQ(design.referenceMethod, ReferenceMethod::Sphere);
}

// A skull may come in any pose (a scanner's frame, a mesh from elsewhere): the CT skull with a 20 mm
// left parietal craniectomy, turned 70° about a skewed axis and moved, gets the same implant, found
// without its centre, as in the scanner's frame.
TEST(ImplantDesign, ASkullInAnyPoseGetsTheSameImplant) {
  const Case c = ctCraniectomy(Eigen::Vector3d(0.55, 0.35, 0.75), 20.0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(70.0 * std::numbers::pi / 180.0, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d move(-150.0, 40.0, 220.0);
  TriMesh posedSkull = c.defect.defective, posedPiece = c.defect.piece;
  transformMesh(posedSkull, turn, move);
  transformMesh(posedPiece, turn, move);
  const ImplantDesign scanner = designImplant(c.defect.defective);
  const ImplantDesign posed = designImplant(posedSkull);
  ASSERT_TRUE(posed.found.has_value());
  EXPECT_EQ(posed.referenceMethod, scanner.referenceMethod);
  // The same defect centre and axis, carried by the motion (measured: 0.64 mm and 0.03°). The search's
  // rays are fixed in the world, so the centre it finds moves with the pose, and the border's centroid,
  // on which the located centre settles, is reached within 0.5 mm from wherever the search began.
  EXPECT_LT((posed.patch.centre - (turn * scanner.patch.centre + move)).norm(), 1.0);
  EXPECT_LT((posed.patch.axis - turn * scanner.patch.axis).norm(), 0.01);
  // The targets for a one-sided defect, against the removed bone in its new pose (measured:
  // mean 0.25 mm, HD95 0.70 mm, Dice 0.948).
  const SurfaceDeviation deviation = surfaceDeviation(posed.solid.outerSurface, outerFacesAlong(posedPiece, posed.patch));
  EXPECT_LT(deviation.mean, 1.0);
  EXPECT_LT(deviation.hd95, 2.0);
  EXPECT_GT(diceOfSolids(posed.solid.mesh, posedPiece, 0.5), 0.85);
  // Moved back, it is the scanner frame's implant (measured: Dice 0.987 between the two).
  TriMesh back = posed.solid.mesh;
  transformMesh(back, turn.transpose(), -(turn.transpose() * move));
  EXPECT_GT(diceOfSolids(back, scanner.solid.mesh, 0.5), 0.95);
}

TEST(ImplantDesign, GivenThicknessAndClearanceShapeTheSolid) {
  const Case& c = leftDefect();
  ImplantDesignOptions options;
  options.defectCentre = c.spec.centre;
  options.solid.thickness = 4.0;
  options.proposal.clearance = 1.0;
  const ImplantDesign design = designImplant(c.defect.defective, options);
  EXPECT_NEAR(design.solid.thicknessMin, 4.0, 0.3);
  EXPECT_NEAR(design.solid.thicknessMax, 4.0, 0.3);
  EXPECT_NEAR(design.borderDistanceMean, 1.0, 0.3);  // the gap to the defect wall
}

TEST(ImplantDesign, SmoothingFollowsEquationOne) {
  // One free marker amid four edge markers within 3 mm, with weight 3; and one far away marker.
  const DefectPatch patch = DefectPatch::from(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  std::vector<ImplantMarker> markers = {
      {"e1", MarkerKind::Edge, MarkerSide::Outside, {2, 0, 1}},   {"e2", MarkerKind::Edge, MarkerSide::Outside, {0, 2, 2}},
      {"e3", MarkerKind::Edge, MarkerSide::Outside, {-2, 0, 3}},  {"e4", MarkerKind::Edge, MarkerSide::Outside, {0, -2, 4}},
      {"s1", MarkerKind::Surface, MarkerSide::Outside, {0, 0, 2}}, {"s2", MarkerKind::Surface, MarkerSide::Outside, {30, 0, 7}}};
  MarkerSmoothingOptions options{3.0, 3.0, 1};
  const std::vector<ImplantMarker> smoothed = smoothMarkers(markers, patch.axis, options);
  EXPECT_NEAR(smoothed[4].position.z(), (1 + 2 + 3 + 4) / 4.0, 1e-12);  // all neighbours weigh the same: the plain mean
  EXPECT_DOUBLE_EQ(smoothed[4].position.x(), 0.0);                       // it moves along the axis only
  EXPECT_EQ(smoothed[5].position, markers[5].position);                  // no neighbours within the radius
  for (int i = 0; i < 4; ++i) EXPECT_EQ(smoothed[i].position, markers[i].position);  // edge markers are immutable
  // With a second free marker in reach the edge weight counts: (3·(1+2+3+4) + 1·h) / (3·4 + 1).
  markers[5].position = {1.0, 1.0, 2.5};
  const std::vector<ImplantMarker> weighted = smoothMarkers(markers, patch.axis, options);
  EXPECT_NEAR(weighted[4].position.z(), (3.0 * 10.0 + 2.5) / 13.0, 1e-12);
  options.radius = 0.0;
  EXPECT_THROW(smoothMarkers(markers, patch.axis, options), Error);
}

TEST(ImplantDesign, TriangulationCoversTheBorderAndRefusesBadMarkers) {
  const DefectPatch patch = DefectPatch::from(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  std::vector<ImplantMarker> markers;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 24;
    markers.push_back({"e" + std::to_string(k), MarkerKind::Edge, MarkerSide::Outside, {10 * std::cos(a), 10 * std::sin(a), 0}});
  }
  for (int x = -6; x <= 6; x += 3)
    for (int y = -6; y <= 6; y += 3)
      markers.push_back({"s" + std::to_string(x) + std::to_string(y), MarkerKind::Surface, MarkerSide::Outside, {double(x), double(y), 0}});
  Eigen::MatrixX3d positions(static_cast<Eigen::Index>(markers.size()), 3);
  for (std::size_t i = 0; i < markers.size(); ++i) positions.row(static_cast<Eigen::Index>(i)) = markers[i].position;
  const MarkerSurface surface = triangulateMarkers(markers, positions, patch);
  EXPECT_NEAR(surfaceArea(surface.mesh), 12.0 * 100.0 * std::sin(std::numbers::pi / 12.0), 1e-9);  // the 24-gon
  EXPECT_GT(faceNormals(surface.mesh).col(2).minCoeff(), 0.99);  // facing out (+axis)
  markers.push_back({"stray", MarkerKind::Surface, MarkerSide::Outside, {15, 0, 0}});
  positions.conservativeResize(positions.rows() + 1, 3);
  positions.row(positions.rows() - 1) = markers.back().position;
  try {
    triangulateMarkers(markers, positions, patch);
    FAIL() << "a marker outside the border was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("stray"), std::string::npos) << error.what();
  }
}

TEST(ImplantDesign, BadInputIsRefusedWithTheReason) {
  auto expectError = [](const TriMesh& skull, const ImplantDesignOptions& options, const std::string& phrase) {
    try {
      designImplant(skull, options);
      ADD_FAILURE() << "no error; expected one saying '" << phrase << "'";
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(phrase), std::string::npos) << error.what();
    }
  };
  expectError(egg(), {}, "--defect-center");  // an intact skull has no defect
  ImplantDesignOptions onBone;  // a centre on the intact egg: no crumb of an implant
  onBone.defectCentre = Eigen::Vector3d(54.2, 10.0, 40.0);
  expectError(egg(), onBone, "the bone is intact at the defect centre");
  ImplantDesignOptions far;
  far.defectCentre = Eigen::Vector3d(500.0, 0.0, 0.0);
  expectError(leftDefect().defect.defective, far, "more than 60 mm from the skull");
  ImplantDesignOptions smoothing;
  smoothing.defectCentre = leftDefect().spec.centre;
  smoothing.smoothing.radius = -1.0;
  expectError(leftDefect().defect.defective, smoothing, "radius x");
  ImplantDesignOptions elsewhere;  // a template mesh that lies nowhere near the defect
  elsewhere.defectCentre = leftDefect().spec.centre;
  elsewhere.referenceMethod = ReferenceMethod::Mesh;
  elsewhere.referenceMesh = sphereMesh(Eigen::Vector3d(-200.0, 0.0, 0.0), 10.0, 16, 32);
  expectError(leftDefect().defect.defective, elsewhere, "does not cover the defect");
  ImplantDesignOptions offSurface;
  offSurface.defectCentre = leftDefect().spec.centre;
  offSurface.markers = std::vector<ImplantMarker>{{"marker-7", MarkerKind::Surface, MarkerSide::Outside, {54.2, 10.0, 60.0}}};
  expectError(leftDefect().defect.defective, offSurface, "marker-7");
}

}  // namespace
}  // namespace calvaria
