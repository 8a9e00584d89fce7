// One evaluation of a plan, on the bundled template plan (the skull cut by three planes, the frontal
// and the occipital bone moved, a strip template on each): the segments are named by their entities'
// seeds under one rule, two seeds in one segment or a seed in none is an error naming the entities,
// and each result is made again only when the value of what it is made from changes.
#include <gtest/gtest.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;
const fs::path kTemplatePlan = fs::path(CALVARIA_ASSETS) / "plans" / "templates.plan.json";

template <typename T>
T& entityOf(Plan& plan, const std::string& id) {
  for (Entity& entity : plan.entities)
    if (auto* found = std::get_if<T>(&entity); found && found->id == id) return *found;
  throw std::runtime_error("no entity " + id);
}

const OsteotomyProduct& osteotomyOf(const Plan& plan) { return std::get<OsteotomyProduct>(*plan.findProduct("osteotomy")); }

// The message of the Error that `make` throws, or "" when it throws none.
template <typename F>
std::string errorOf(F&& make) {
  try {
    make();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

class PlanEvaluationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { plan_ = new Plan(loadPlan(kTemplatePlan)); }
  static void TearDownTestSuite() { delete plan_; }
  static Plan* plan_;
};
Plan* PlanEvaluationTest::plan_ = nullptr;

TEST_F(PlanEvaluationTest, NamesEachSegmentByTheEntityWhoseSeedItHolds) {
  PlanEvaluation evaluation(kTemplatePlan);
  const EvaluatedOsteotomy& osteotomy = evaluation.osteotomy(*plan_, osteotomyOf(*plan_));
  ASSERT_GE(osteotomy.segments.size(), 3u);  // at least the frontal bone, the occipital bone and the rest
  int named = 0;
  for (const EvaluatedSegment& segment : osteotomy.segments) {
    EXPECT_EQ(segment.number, static_cast<std::size_t>(&segment - osteotomy.segments.data()) + 1);
    if (!segment.entity) {
      EXPECT_TRUE(segment.pose().isApprox(Eigen::Isometry3d::Identity()));
      continue;
    }
    ++named;
    EXPECT_TRUE(segment.index->contains(segment.entity->seed)) << segment.entity->id;
    EXPECT_TRUE(segment.pose().isApprox(segment.entity->pose()));
  }
  EXPECT_EQ(named, 2);
  const EvaluatedSegment* frontal = osteotomy.segmentOf("bone-segment-4");
  const EvaluatedSegment* occipital = osteotomy.segmentOf("bone-segment-5");
  ASSERT_NE(frontal, nullptr);
  ASSERT_NE(occipital, nullptr);
  EXPECT_NE(frontal->number, occipital->number);
  // The frontal bone lies in front of the coronal cut (y < -40 mm), the occipital one behind y = 40.
  EXPECT_LT(frontal->mesh->V.col(1).maxCoeff(), -39.0);
  EXPECT_GT(occipital->mesh->V.col(1).minCoeff(), 39.0);
}

TEST_F(PlanEvaluationTest, TwoSeedsInOneSegmentIsAnErrorNamingBoth) {
  Plan plan = *plan_;
  entityOf<BoneSegmentEntity>(plan, "bone-segment-5").seed = Eigen::Vector3d(0.0, -70.0, 150.0);  // in the frontal bone
  PlanEvaluation evaluation(kTemplatePlan);
  const std::string message = errorOf([&] { evaluation.osteotomy(plan, osteotomyOf(plan)); });
  EXPECT_NE(message.find("'bone-segment-4'"), std::string::npos) << message;
  EXPECT_NE(message.find("'bone-segment-5'"), std::string::npos) << message;
  EXPECT_NE(message.find("same segment of osteotomy 'osteotomy'"), std::string::npos) << message;
}

TEST_F(PlanEvaluationTest, ASeedInNoSegmentIsAnErrorNamingIt) {
  Plan plan = *plan_;
  entityOf<BoneSegmentEntity>(plan, "bone-segment-4").seed = Eigen::Vector3d(0.0, 0.0, 500.0);  // above the head
  PlanEvaluation evaluation(kTemplatePlan);
  const std::string message = errorOf([&] { evaluation.osteotomy(plan, osteotomyOf(plan)); });
  EXPECT_NE(message.find("bone segment 'bone-segment-4'"), std::string::npos) << message;
  EXPECT_NE(message.find("lies in no segment"), std::string::npos) << message;
}

TEST_F(PlanEvaluationTest, CutsAgainOnlyWhenTheCutsChange) {
  Plan plan = *plan_;
  PlanEvaluation evaluation(kTemplatePlan);
  const std::shared_ptr<const BoneCut> first = evaluation.osteotomy(plan, osteotomyOf(plan)).cut;

  // Moving a segment, renaming it or adding an entity does not cut again.
  entityOf<BoneSegmentEntity>(plan, "bone-segment-4").translation += Eigen::Vector3d(0.0, -5.0, 0.0);
  entityOf<BoneSegmentEntity>(plan, "bone-segment-4").name = "Forehead";
  plan.entities.push_back(ReferencePoint{plan.newEntityId("reference-point"), "bregma", Eigen::Vector3d(0.0, 0.0, 200.0)});
  const EvaluatedOsteotomy& moved = evaluation.osteotomy(plan, osteotomyOf(plan));
  EXPECT_EQ(moved.cut, first);
  EXPECT_TRUE(moved.segmentOf("bone-segment-4")->pose().translation().isApprox(Eigen::Vector3d(0.0, -13.0, 2.0)));

  // A plane tilted by a degree, or another kerf, does.
  entityOf<CuttingPlaneEntity>(plan, "cutting-plane-3").plane.normal = Eigen::Vector3d(0.0, 1.0, 0.0175).normalized();
  const std::shared_ptr<const BoneCut> tilted = evaluation.osteotomy(plan, osteotomyOf(plan)).cut;
  EXPECT_NE(tilted, first);
  std::get<OsteotomyProduct>(plan.products[0]).kerfMm = 2.0;
  EXPECT_NE(evaluation.osteotomy(plan, osteotomyOf(plan)).cut, tilted);

  // Held cuts stand in for the plan's: the plane as it was, whatever the plan says now.
  evaluation.holdCuts({{"osteotomy", osteotomyCuts(osteotomyOf(*plan_), *plan_)}});
  const std::size_t asPlanned = PlanEvaluation(kTemplatePlan).osteotomy(*plan_, osteotomyOf(*plan_)).segments.size();
  const EvaluatedOsteotomy& held = evaluation.osteotomy(plan, osteotomyOf(plan));
  EXPECT_EQ(held.cuts, osteotomyCuts(osteotomyOf(*plan_), *plan_));
  EXPECT_EQ(held.segments.size(), asPlanned);
}

TEST_F(PlanEvaluationTest, LaysOutATemplateAgainOnlyWhenItsLayoutChanges) {
  Plan plan = *plan_;
  PlanEvaluation evaluation(kTemplatePlan);
  const EvaluatedTemplate first = evaluation.stripTemplate(plan, entityOf<StripTemplateEntity>(plan, "strip-template-9"));
  ASSERT_TRUE(first.made);
  EXPECT_EQ(first.made->strips.strips.size(), 4u);  // the main strip and three vertical ones
  const BoneSegmentEntity& frontal = entityOf<BoneSegmentEntity>(plan, "bone-segment-4");
  EXPECT_TRUE(first.pose.isApprox(frontal.pose()));

  // The segment moved and the template renamed: the same layout, moved with its segment.
  entityOf<BoneSegmentEntity>(plan, "bone-segment-4").translation = Eigen::Vector3d(0.0, -20.0, 0.0);
  entityOf<StripTemplateEntity>(plan, "strip-template-9").name = "Forehead template";
  const EvaluatedTemplate moved = evaluation.stripTemplate(plan, entityOf<StripTemplateEntity>(plan, "strip-template-9"));
  EXPECT_EQ(moved.made, first.made);
  EXPECT_TRUE(moved.pose.translation().isApprox(Eigen::Vector3d(0.0, -20.0, 0.0)));

  // Wider strips: laid out again, 7 mm wide.
  entityOf<StripTemplateEntity>(plan, "strip-template-9").stripWidthMm = 7.0;
  const EvaluatedTemplate wider = evaluation.stripTemplate(plan, entityOf<StripTemplateEntity>(plan, "strip-template-9"));
  EXPECT_NE(wider.made, first.made);
  EXPECT_DOUBLE_EQ(wider.made->strips.stripWidthMm, 7.0);

  // A main point off the bone: an error naming the template and its segment, and again unchanged.
  entityOf<StripTemplateEntity>(plan, "strip-template-9").mainPoints[0] = Eigen::Vector3d(0.0, -200.0, 150.0);
  for (int attempt = 0; attempt < 2; ++attempt) {
    const std::string message = errorOf([&] { evaluation.stripTemplate(plan, entityOf<StripTemplateEntity>(plan, "strip-template-9")); });
    EXPECT_NE(message.find("strip template 'strip-template-9' on segment 'bone-segment-4'"), std::string::npos) << message;
  }
}

TEST_F(PlanEvaluationTest, NamesMovedSegmentsByTheirMovedSeeds) {
  PlanEvaluation evaluation(kTemplatePlan);
  const EvaluatedOsteotomy& osteotomy = evaluation.osteotomy(*plan_, osteotomyOf(*plan_));
  // The segments as a run writes them: each where its entity moves it.
  std::vector<TriMesh> written;
  for (const EvaluatedSegment& segment : osteotomy.segments) {
    TriMesh mesh = *segment.mesh;
    const Eigen::Isometry3d pose = segment.pose();
    transformMesh(mesh, pose.linear(), pose.translation());
    written.push_back(std::move(mesh));
  }
  std::vector<SurfaceIndex> indexes(written.begin(), written.end());
  std::vector<const SurfaceIndex*> segments;
  for (const SurfaceIndex& index : indexes) segments.push_back(&index);
  const std::vector<const BoneSegmentEntity*> named = segmentEntities(*plan_, osteotomyOf(*plan_), segments, true);
  ASSERT_EQ(named.size(), osteotomy.segments.size());
  for (std::size_t k = 0; k < named.size(); ++k) EXPECT_EQ(named[k], osteotomy.segments[k].entity) << k;
}

// An implant design on the egg skull with a 22 mm defect cut by an earlier product of the run: the
// design is made once for a value of its entity and its skull, and again when a parameter changes.
TEST(PlanEvaluationImplant, DesignsAgainOnlyWhenTheEntityOrTheSkullChanges) {
  const Eigen::Vector3d centre(54.2, 10.0, 40.0);  // on the egg's outer surface, left side
  Plan plan;
  plan.id = "egg";
  ImplantDesignEntity design;
  design.id = plan.newEntityId("implant-design");
  design.skull = "egg-with-defect";
  design.defectCentre = centre;
  design.thicknessMm = 3.0;  // a plate of one thickness
  plan.entities.push_back(design);
  DefectSpec spec;
  spec.centre = centre;
  spec.radius = 22.0;
  PlanEvaluation evaluation(kTemplatePlan);
  evaluation.made("egg-with-defect", makeDefect(testing::eggSkull(), spec));
  EXPECT_GT(evaluation.defect("egg-with-defect").piece.F.rows(), 0);
  EXPECT_NE(errorOf([&] { evaluation.defect("no-such-defect"); }).find("'no-such-defect' has not been made"), std::string::npos);

  const std::shared_ptr<const ImplantDesign> first = evaluation.implant(plan, std::get<ImplantDesignEntity>(plan.entities[0]));
  ASSERT_TRUE(first);
  EXPECT_GT(first->solid.volume, 0.0);
  EXPECT_EQ(evaluation.implant(plan, std::get<ImplantDesignEntity>(plan.entities[0])), first);  // asked again: the same design
  std::get<ImplantDesignEntity>(plan.entities[0]).name = "Left parietal";  // a name shapes nothing
  EXPECT_EQ(evaluation.implant(plan, std::get<ImplantDesignEntity>(plan.entities[0])), first);

  // 5 mm thick instead of 3: designed again, and heavier.
  std::get<ImplantDesignEntity>(plan.entities[0]).thicknessMm = 5.0;
  const std::shared_ptr<const ImplantDesign> thicker = evaluation.implant(plan, std::get<ImplantDesignEntity>(plan.entities[0]));
  EXPECT_NE(thicker, first);
  EXPECT_GT(thicker->solid.volume, first->solid.volume);

  // Another skull of that id (the defect made again): designed again.
  spec.radius = 18.0;
  evaluation.made("egg-with-defect", makeDefect(testing::eggSkull(), spec));
  EXPECT_NE(evaluation.implant(plan, std::get<ImplantDesignEntity>(plan.entities[0])), thicker);
}

}  // namespace
}  // namespace calvaria
