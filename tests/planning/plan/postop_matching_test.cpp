// The plan against the outcome: a post-operative skull made from the bundled template plan (its
// frontal bone advanced, its occipital bone set back) with each moved segment off its plan by a known
// error of 1.5-3 mm and 1-5°, the whole skull then in another scanner's pose. matchPostop finds each
// error back within 0.2 mm (no point of the segment further from where the error put it) and 0.3°.
// A plan that moves nothing, or everything, is refused by name.
//
// A cranioplasty: an oval piece cut out of the egg skull stands for its implant, set in its defect
// 2 mm and 2.5° off the plan. Matched to its own surface, the implant's error is found back within
// 0.05 mm and 0.05° (its surface is exact); without it, only how far it lies from the skull. A scan
// in a pose far from the plan's is placed by landmarks first.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/postop_matching.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;
const fs::path kTemplatePlan = fs::path(CALVARIA_ASSETS) / "plans" / "templates.plan.json";

// A rotation of `degrees` about `axis` through `centre`, then a shift.
RigidMotion errorAbout(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double degrees, const Eigen::Vector3d& shift) {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  m.translation = centre - m.rotation * centre + shift;
  return m;
}

TEST(PostopMatching, FindsEachMovedSegmentsKnownErrorBack) {
  const Plan plan = loadPlan(kTemplatePlan);
  PlanEvaluation evaluation(kTemplatePlan);
  const auto& osteotomy = std::get<OsteotomyProduct>(plan.products.front());
  const EvaluatedOsteotomy& evaluated = evaluation.osteotomy(plan, osteotomy);

  // The scanner's pose of the post-operative skull: 7° about a tilted axis, 20 mm off.
  const RigidMotion scanner = errorAbout(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 1.0, 0.3), 7.0, Eigen::Vector3d(20.0, -12.0, 35.0));
  const std::vector<std::pair<Eigen::Vector3d, double>> errors = {{Eigen::Vector3d(1.0, -2.0, 1.5), 3.0}, {Eigen::Vector3d(-1.0, 1.0, 0.5), 4.5}};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d(1.0, 0.2, 0.1), Eigen::Vector3d(0.1, 0.3, 1.0)};
  TriMesh postop;
  std::map<std::string, RigidMotion> truth;
  std::size_t movedCount = 0;
  for (const EvaluatedSegment& segment : evaluated.segments) {
    TriMesh piece = *segment.mesh;
    const Eigen::Isometry3d pose = segment.pose();
    transformMesh(piece, pose.linear(), pose.translation());
    if (!pose.isApprox(Eigen::Isometry3d::Identity())) {
      ASSERT_LT(movedCount, errors.size());
      const Eigen::Vector3d centre = piece.V.colwise().mean().transpose();
      const RigidMotion error = errorAbout(centre, axes[movedCount], errors[movedCount].second, errors[movedCount].first);
      transformMesh(piece, error.rotation, error.translation);
      truth[segment.entity->id] = error;
      ++movedCount;
    }
    appendMesh(postop, piece);
  }
  ASSERT_EQ(movedCount, 2u);
  transformMesh(postop, scanner.rotation, scanner.translation);

  const PostopOutcome outcome = matchPostop(plan, evaluation, postop);
  // The unmoved bone is found where the scanner put it.
  for (const EvaluatedSegment& segment : evaluated.segments) {
    if (!segment.pose().isApprox(Eigen::Isometry3d::Identity())) continue;
    EXPECT_LT((moved(segment.mesh->V, outcome.planToPostop) - moved(segment.mesh->V, scanner)).rowwise().norm().maxCoeff(), 0.05);
  }
  ASSERT_EQ(outcome.segments.size(), 2u);
  for (const PieceOutcome& s : outcome.segments) {
    SCOPED_TRACE(s.name);
    const RigidMotion& error = truth.at(s.id);
    const EvaluatedSegment& segment = *evaluated.segmentOf(s.id);
    const RigidMotion planned{segment.pose().linear(), segment.pose().translation()};
    const Eigen::MatrixX3d where = moved(segment.mesh->V, planned);
    EXPECT_LT((moved(where, s.plannedToAchieved) - moved(where, error)).rowwise().norm().maxCoeff(), 0.2);
    const RigidMotion difference = s.plannedToAchieved.then(error.inverse());
    EXPECT_LT(difference.angleDegrees(), 0.3);
    EXPECT_NEAR(s.rotationDegrees, error.angleDegrees(), 0.3);
    const Eigen::Vector3d centroid = where.colwise().mean().transpose();
    EXPECT_LT((s.centroidShiftMm - (error.apply(centroid) - centroid)).norm(), 0.2);
    // The planned segment lies off the outcome by about the error; the achieved one on it.
    EXPECT_GT(s.plannedAgainstOutcome.statistics.unsignedMm.mean, 0.5);
    EXPECT_LT(s.fitRmsMm, 0.05);
  }
}

TEST(PostopMatching, APlanThatMovesNothingOrEverythingIsRefused) {
  Plan plan = loadPlan(kTemplatePlan);
  PlanEvaluation evaluation(kTemplatePlan);
  const TriMesh skull = *evaluation.mesh(plan, plan.inputs.front().id);
  for (Entity& entity : plan.entities)
    if (auto* segment = std::get_if<BoneSegmentEntity>(&entity)) segment->rotation = Eigen::Quaterniond::Identity(), segment->translation.setZero();
  try {
    matchPostop(plan, evaluation, skull);
    FAIL() << "a plan that moves nothing was matched";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("moves no bone segment"), std::string::npos) << e.what();
  }
  Plan noOsteotomy = plan;
  noOsteotomy.products.clear();
  EXPECT_THROW(matchPostop(noOsteotomy, evaluation, skull), Error);
}

TEST(PostopMatching, FindsTheImplantsKnownErrorBackOnItsOwnSurface) {
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(54.2, 10.0, 40.0);  // on the egg's outer surface, left side
  spec.radius = 20.0;
  spec.aspect = 1.6;
  spec.orientationDegrees = 30.0;
  const DefectResult defect = makeDefect(testing::eggSkull(), spec);
  PlannedDevices devices;
  devices.skull = defect.defective;
  devices.devices.push_back({PlannedDevice::Kind::Implant, "implant", "implant.stl", defect.piece, nullptr});

  // The egg is smoother than a skull, and nearly as symmetric front to back as side to side: a
  // smaller scanner pose than the template plan's, that ICP from no landmarks finds.
  const RigidMotion scanner = errorAbout(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 1.0, 0.3), 3.0, Eigen::Vector3d(4.0, -3.0, 5.0));
  const Eigen::Vector3d centre = defect.piece.V.colwise().mean().transpose();
  const RigidMotion error = errorAbout(centre, Eigen::Vector3d(0.3, 1.0, 0.2), 2.5, Eigen::Vector3d(1.2, 1.5, -0.8));
  TriMesh achieved = defect.piece;
  transformMesh(achieved, error.rotation, error.translation);
  transformMesh(achieved, scanner.rotation, scanner.translation);
  TriMesh postop = defect.defective;
  transformMesh(postop, scanner.rotation, scanner.translation);
  appendMesh(postop, achieved);

  const Plan plan;  // cuts nothing: the skull the implant was designed on is the unmoved bone
  PlanEvaluation evaluation(kTemplatePlan);
  {
    SCOPED_TRACE("without its own surface");
    const PostopOutcome outcome = matchPostop(plan, evaluation, postop, devices);
    EXPECT_TRUE(outcome.baseIsDeviceSkull);
    EXPECT_LT((moved(defect.defective.V, outcome.planToPostop) - moved(defect.defective.V, scanner)).rowwise().norm().maxCoeff(), 0.05);
    ASSERT_EQ(outcome.devices.size(), 1u);
    EXPECT_FALSE(outcome.devices[0].poseFound);
    EXPECT_FALSE(outcome.devices[0].measuredAgainstOwnSurface);
    EXPECT_GT(outcome.devices[0].plannedAgainstOutcome.statistics.unsignedMm.mean, 0.15);  // the error shows against the skull
  }
  devices.devices[0].achieved = &achieved;
  const PostopOutcome outcome = matchPostop(plan, evaluation, postop, devices);
  ASSERT_EQ(outcome.devices.size(), 1u);
  const PieceOutcome& found = outcome.devices[0];
  ASSERT_TRUE(found.poseFound);
  EXPECT_TRUE(found.measuredAgainstOwnSurface);
  EXPECT_EQ(found.label(), "implant.stl");
  EXPECT_LT((moved(defect.piece.V, found.plannedToAchieved) - moved(defect.piece.V, error)).rowwise().norm().maxCoeff(), 0.05);
  EXPECT_LT(found.plannedToAchieved.then(error.inverse()).angleDegrees(), 0.05);
  EXPECT_LT(found.fitRmsMm, 0.02);
  EXPECT_GT(found.plannedAgainstOutcome.statistics.unsignedMm.mean, 0.3);  // the planned implant off the achieved one

  // A scan far from the plan's pose (25°, 60 mm), from which ICP alone does not converge: four
  // landmarks picked within a millimetre place it, and the implant's error is found back as before.
  {
    SCOPED_TRACE("far pose, from landmarks");
    const RigidMotion far = errorAbout(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 1.0, -0.3), 25.0, Eigen::Vector3d(40.0, -30.0, 35.0));
    TriMesh farPostop = postop, farAchieved = achieved;
    const RigidMotion further = scanner.inverse().then(far);
    transformMesh(farPostop, further.rotation, further.translation);
    transformMesh(farAchieved, further.rotation, further.translation);
    PlannedDevices farDevices = devices;
    farDevices.devices[0].achieved = &farAchieved;
    PostopOptions options;
    const Eigen::Index picks[] = {0, defect.defective.V.rows() / 3, 2 * defect.defective.V.rows() / 3, defect.defective.V.rows() - 1};
    options.baseLandmarks.onA.resize(4, 3);
    options.baseLandmarks.onB.resize(4, 3);
    const Eigen::Vector3d slips[] = {{0.6, -0.3, 0.2}, {-0.4, 0.5, 0.3}, {0.2, 0.2, -0.7}, {-0.5, -0.4, 0.1}};  // how far each pick is off
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = defect.defective.V.row(picks[k]).transpose();
      options.baseLandmarks.onA.row(k) = p.transpose();
      options.baseLandmarks.onB.row(k) = (far.apply(p) + slips[k]).transpose();
    }
    const PostopOutcome placed = matchPostop(plan, evaluation, farPostop, farDevices, options);
    EXPECT_LT((moved(defect.defective.V, placed.planToPostop) - moved(defect.defective.V, far)).rowwise().norm().maxCoeff(), 0.05);
    ASSERT_TRUE(placed.baseLandmarkRmsMm.has_value());
    EXPECT_LT(*placed.baseLandmarkRmsMm, 1.0);
    ASSERT_TRUE(placed.devices[0].poseFound);
    EXPECT_LT((moved(defect.piece.V, placed.devices[0].plannedToAchieved) - moved(defect.piece.V, error)).rowwise().norm().maxCoeff(), 0.05);
  }

  // Nothing to match the skull to: no osteotomy, no device.
  try {
    matchPostop(plan, evaluation, postop);
    FAIL() << "a plan with nothing in it was matched";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no osteotomy, implant or plate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace calvaria
