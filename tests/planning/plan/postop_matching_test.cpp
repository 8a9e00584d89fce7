// The plan against the outcome: a post-operative skull made from the bundled template plan (its
// frontal bone advanced, its occipital bone set back) with each moved segment off its plan by a known
// error of 1.5-3 mm and 1-5°, the whole skull then in another scanner's pose. matchPostop finds each
// error back within 0.2 mm (no point of the segment further from where the error put it) and 0.3°.
// A plan that moves nothing, or everything, is refused by name.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/postop_matching.hpp"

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
  for (const SegmentOutcome& s : outcome.segments) {
    SCOPED_TRACE(s.name);
    const RigidMotion& error = truth.at(s.entityId);
    const EvaluatedSegment& segment = *evaluated.segmentOf(s.entityId);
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

}  // namespace
}  // namespace calvaria
