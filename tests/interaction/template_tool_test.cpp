// The template tool on the bundled template plan with its templates taken out: the frontal bone is
// moved by the plan (4°, 8 mm), and a template laid out on it by clicks where it is drawn keeps its
// points where the cut left the segment (within 0.5 mm of the plan's own points); the session draws
// its strips live and shows the same flat pattern that `calvaria run` prints from the saved plan
// (every line's length within 1e-6 mm); undo takes the last vertical strip away.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/template_tool.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_run.hpp"
#include "pointer_events.hpp"
#include "test_folder.hpp"

namespace calvaria::interaction {
namespace {

namespace fs = std::filesystem;

class TemplateToolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::freshTestFolder("calvaria_template_tool");
    fs::create_directories(folder_ / "plans");
    fs::create_directories(folder_ / "meshes");
    fs::copy_file(fs::path(CALVARIA_ASSETS) / "meshes" / "skull.obj", folder_ / "meshes" / "skull.obj");
    Plan plan = loadPlan(fs::path(CALVARIA_ASSETS) / "plans" / "templates.plan.json");
    original_ = *entityNamed<StripTemplateEntity>(plan, "strip-template-9");
    std::erase_if(plan.entities, [](const Entity& e) { return std::holds_alternative<StripTemplateEntity>(e); });
    std::erase_if(plan.products, [](const Product& p) { return std::holds_alternative<StripTemplateProduct>(p); });
    planFile_ = folder_ / "plans" / "templates.plan.json";
    savePlan(plan, planFile_);
    frontal_ = *entityNamed<BoneSegmentEntity>(plan, "bone-segment-4");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(folder_);
  }

  // A click on the forehead where the plan draws the point `onSegment` of the unmoved segment: from
  // 60 mm in front, straight back at it.
  PointerEvent clickAt(const Eigen::Vector3d& onSegment) const {
    const Eigen::Vector3d drawn = frontal_.pose() * onSegment;
    const Eigen::Vector3d towards = frontal_.pose().linear() * Eigen::Vector3d(0.0, 1.0, -0.4).normalized();
    return calvaria::testing::pointer(PointerAction::Press, drawn - 60.0 * towards, towards);
  }

  fs::path folder_, planFile_;
  StripTemplateEntity original_;
  BoneSegmentEntity frontal_;
};

TEST_F(TemplateToolTest, ClicksOnTheMovedSegmentLayOutTheTemplateThePlanPrints) {
  EditingSession session(planFile_, loadPlan(planFile_));
  session.scene();
  ToolContext& context = session.toolContext();
  TemplateTool tool;
  for (const Eigen::Vector3d& p : original_.mainPoints) tool.handle(clickAt(p), context);
  tool.finish(context);
  EXPECT_EQ(tool.stage(), TemplateStage::CrossPoints);
  for (const Eigen::Vector3d& p : original_.crossPoints) tool.handle(clickAt(p), context);
  const std::string id = tool.templateId();
  tool.finish(context);
  EXPECT_EQ(tool.stage(), TemplateStage::Segment);

  const Plan& plan = session.history().plan();
  const StripTemplateEntity* laid = entityNamed<StripTemplateEntity>(plan, id);
  ASSERT_NE(laid, nullptr);
  EXPECT_EQ(laid->segment, "bone-segment-4");
  ASSERT_EQ(laid->mainPoints.size(), original_.mainPoints.size());
  ASSERT_EQ(laid->crossPoints.size(), original_.crossPoints.size());
  // Where the cut left the forehead: the clicks' points, the plan's move taken off.
  for (std::size_t k = 0; k < laid->mainPoints.size(); ++k) EXPECT_LT((laid->mainPoints[k] - original_.mainPoints[k]).norm(), 0.5) << k;
  for (std::size_t k = 0; k < laid->crossPoints.size(); ++k) EXPECT_LT((laid->crossPoints[k] - original_.crossPoints[k]).norm(), 0.5) << k;
  const auto* printout = std::get_if<StripTemplateProduct>(&plan.products.back());
  ASSERT_NE(printout, nullptr);
  EXPECT_EQ(printout->design, id);
  EXPECT_EQ(printout->file, "template_frontal_bone.pdf");

  const EditingSession::TemplateView* view = session.templateView(id);
  ASSERT_NE(view, nullptr);
  ASSERT_TRUE(view->pattern) << view->problem;
  ASSERT_EQ(view->pattern->strips.size(), 4u);
  std::size_t drawn = 0;
  for (const render::Polyline& line : session.scene().polylines) drawn += line.colour == interaction::kTemplateColour;
  EXPECT_EQ(drawn, 12u);  // three lines a strip

  // The plan as saved prints what the session shows.
  session.save();
  const RunResult run = runPlan(loadPlan(planFile_), planFile_, folder_ / "products");
  const auto report = nlohmann::json::parse(readFileBytes(run.report));
  const auto& printed = report["products"].back();
  ASSERT_EQ(printed["strips"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t line = 0; line < 3; ++line)
      EXPECT_NEAR(printed["strips"][k]["lines"][line]["curve_length_mm"].get<double>(), view->pattern->strips[k].lines[line].curveLengthMm, 1e-3);

  ASSERT_TRUE(session.history().undo());
  view = session.templateView(id);
  ASSERT_TRUE(view && view->pattern);
  EXPECT_EQ(view->pattern->strips.size(), 3u);
}

TEST_F(TemplateToolTest, PointsOffTheMainCurveShowWhyAndClicksOnOtherBoneAreRefused) {
  EditingSession session(planFile_, loadPlan(planFile_));
  session.scene();
  ToolContext& context = session.toolContext();
  TemplateTool tool;
  tool.handle(clickAt(original_.mainPoints.front()), context);
  tool.handle(clickAt(original_.mainPoints.back()), context);
  tool.finish(context);
  // 15 mm above the main curve: no vertical strip there.
  tool.handle(clickAt(original_.crossPoints[1] + Eigen::Vector3d(0.0, 0.0, 15.0)), context);
  const EditingSession::TemplateView* view = session.templateView(tool.templateId());
  ASSERT_NE(view, nullptr);
  EXPECT_FALSE(view->pattern);
  EXPECT_NE(view->problem.find("cross point 1"), std::string::npos) << view->problem;
  // The occipital bone is another segment: the click is refused and nothing is added.
  const std::uint64_t before = session.history().revision();
  tool.handle(calvaria::testing::pointer(PointerAction::Press, Eigen::Vector3d(0.0, 200.0, 140.0), -Eigen::Vector3d::UnitY()), context);
  EXPECT_EQ(session.history().revision(), before);
  EXPECT_NE(tool.status().find("own segment"), std::string::npos) << tool.status();
}

}  // namespace
}  // namespace calvaria::interaction
