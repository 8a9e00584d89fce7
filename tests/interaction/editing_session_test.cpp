// A plan open for editing: the osteotomy's segments are cut from the plan and every one is named
// (one undo step), the scene shows them where the plan puts them, a drag with the move tool moves
// the drawn segment and the picked one, undo puts both back, and saving writes the plan and drops
// the autosave. Tolerances in mm.
#include <gtest/gtest.h>

#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/planning/file_io.hpp"

namespace calvaria::interaction {
namespace {

namespace fs = std::filesystem;

class EditingSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / "calvaria_editing_session_test";
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    fs::copy_file(fs::path(CALVARIA_TEST_DATA) / "good" / "cube_ascii.stl", folder_ / "cube.stl");  // [0, 10]³
    plan_.id = "editing";
    plan_.date = "2026-12-13";
    plan_.inputs = {{"cube", InputKind::Mesh, "cube.stl", std::nullopt}};
    plan_.entities.push_back(CuttingPlaneEntity{"cutting-plane-1", "", Plane{Eigen::Vector3d(5.0, 5.0, 5.0), Eigen::Vector3d::UnitX()}});
    BoneSegmentEntity named;
    named.id = "bone-segment-2";
    named.name = "right block";
    named.osteotomy = "cut";
    named.seed = Eigen::Vector3d(8.0, 5.0, 5.0);
    plan_.entities.push_back(named);
    plan_.nextEntityNumber = 3;
    OsteotomyProduct cut;
    cut.id = "cut", cut.input = "cube", cut.file = "block.stl", cut.planes = {"cutting-plane-1"}, cut.kerfMm = 0.0;
    plan_.products = {cut};
    planFile_ = folder_ / "plan.json";
    savePlan(plan_, planFile_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path folder_, planFile_;
  Plan plan_;
};

PointerEvent alongMinusX(PointerAction action, double y, double z) {
  PointerEvent e;
  e.action = action, e.origin = Eigen::Vector3d(40.0, y, z), e.direction = -Eigen::Vector3d::UnitX(), e.buttons = button::kPrimary;
  return e;
}

glm::mat4 transformOf(EditingSession& session, const std::string& name) {
  for (const render::SceneMesh& mesh : session.scene().meshes)
    if (mesh.name == name) return mesh.transform;
  return glm::mat4(0.0f);
}

TEST_F(EditingSessionTest, SegmentsAreShownMovedAndPutBackByUndo) {
  EditingSession session(planFile_, loadPlan(planFile_));
  EXPECT_EQ(session.history().stepNames().size(), 1u);  // opening changes nothing
  EXPECT_EQ(session.scene().meshes.size(), 2u);
  EXPECT_EQ(session.scene().planes.size(), 1u);  // the cutting plane, drawn

  // Drag the right block 10 mm up along z, grabbed on its +x face.
  MoveSegmentTool tool;
  tool.setConstraint(MoveMode::Translate, Eigen::Vector3d::UnitZ());
  tool.handle(alongMinusX(PointerAction::Press, 5.0, 5.0), session.toolContext());
  ASSERT_TRUE(tool.grabbing());
  tool.handle(alongMinusX(PointerAction::Drag, 5.0, 15.0), session.toolContext());
  tool.handle(alongMinusX(PointerAction::Release, 5.0, 15.0), session.toolContext());
  EXPECT_NEAR(transformOf(session, "bone-segment-2")[3][2], 10.0f, 1e-4f);
  const auto picked = session.index().pick(Eigen::Vector3d(40.0, 5.0, 15.0), -Eigen::Vector3d::UnitX());
  ASSERT_TRUE(picked);
  EXPECT_NEAR(picked->position.x(), 10.0, 1e-5);

  // Undo: the drawn block and the picked one are back.
  ASSERT_TRUE(session.history().undo());
  EXPECT_NEAR(transformOf(session, "bone-segment-2")[3][2], 0.0f, 1e-6f);
  EXPECT_FALSE(session.index().pick(Eigen::Vector3d(40.0, 5.0, 15.0), -Eigen::Vector3d::UnitX()));
  ASSERT_TRUE(session.history().redo());
  EXPECT_NEAR(transformOf(session, "bone-segment-2")[3][2], 10.0f, 1e-4f);

  // Every step was autosaved; saving writes the plan and drops the autosave.
  EXPECT_TRUE(fs::exists(autosavePath(planFile_)));
  session.save();
  EXPECT_FALSE(fs::exists(autosavePath(planFile_)));
  const Plan saved = loadPlan(planFile_);
  EXPECT_NEAR(std::get<BoneSegmentEntity>(*saved.findEntity("bone-segment-2")).translation.z(), 10.0, 0.01);
}

TEST_F(EditingSessionTest, ThePieceNoEntityNamesIsNamedByItsFirstMoveInTheSameStep) {
  EditingSession session(planFile_, loadPlan(planFile_));
  MoveSegmentTool tool;
  tool.setConstraint(MoveMode::Translate, Eigen::Vector3d::UnitY());
  // The left block (x < 5), seen from -x, dragged 5 mm along y.
  const auto fromLeft = [](PointerAction action, double y) {
    PointerEvent e;
    e.action = action, e.origin = Eigen::Vector3d(-40.0, y, 5.0), e.direction = Eigen::Vector3d::UnitX(), e.buttons = button::kPrimary;
    return e;
  };
  tool.handle(fromLeft(PointerAction::Press, 5.0), session.toolContext());
  ASSERT_TRUE(tool.grabbing());
  tool.handle(fromLeft(PointerAction::Drag, 10.0), session.toolContext());
  tool.handle(fromLeft(PointerAction::Release, 10.0), session.toolContext());
  ASSERT_EQ(session.history().stepNames().size(), 2u);
  const Entity* named = session.history().plan().findEntity("bone-segment-3");
  ASSERT_NE(named, nullptr);
  const auto& segment = std::get<BoneSegmentEntity>(*named);
  EXPECT_LT(segment.seed.x(), 5.0);
  EXPECT_NEAR(segment.translation.y(), 5.0, 1e-9);
  EXPECT_NEAR(transformOf(session, "bone-segment-3")[3][1], 5.0f, 1e-5f);
  // Undone, the name goes with the move; the piece can be moved (and named) again.
  ASSERT_TRUE(session.history().undo());
  EXPECT_EQ(session.history().plan().findEntity("bone-segment-3"), nullptr);
  tool.handle(fromLeft(PointerAction::Press, 5.0), session.toolContext());
  EXPECT_TRUE(tool.grabbing());
  tool.cancel(session.toolContext());
}

TEST_F(EditingSessionTest, CuttingAlongANewPlaneSplitsTheBoneAndUndoJoinsItAgain) {
  EditingSession session(planFile_, loadPlan(planFile_));
  ASSERT_EQ(session.scene().meshes.size(), 2u);
  session.history().apply("add cutting plane", [](Plan& plan) {
    plan.entities.push_back(CuttingPlaneEntity{plan.newEntityId("cutting-plane"), "", Plane{Eigen::Vector3d(5.0, 5.0, 5.0), Eigen::Vector3d::UnitZ()}});
  });
  ASSERT_TRUE(session.cutAlong("cutting-plane-3"));
  EXPECT_FALSE(session.cutAlong("cutting-plane-3"));  // already cut
  EXPECT_EQ(session.scene().meshes.size(), 4u);       // both blocks split in two
  const auto& cut = std::get<OsteotomyProduct>(session.history().plan().products[0]);
  EXPECT_EQ(cut.planes.back(), "cutting-plane-3");
  ASSERT_TRUE(session.history().undo());
  EXPECT_EQ(session.scene().meshes.size(), 2u);
}

// A closed cut path on the top of the right block: the cut joins the osteotomy's paths and lifts a
// plug out of the block; the path is drawn on the bone; undo puts the block back whole.
TEST_F(EditingSessionTest, CuttingAlongAClosedPathLiftsAPlugOutAndUndoPutsItBack) {
  EditingSession session(planFile_, loadPlan(planFile_));
  ASSERT_EQ(session.scene().meshes.size(), 2u);
  CutPathEntity plug{"cut-path-3", "", {}, true};
  for (int k = 0; k < 8; ++k) {
    const double a = 2.0 * EIGEN_PI * k / 8;
    plug.points.emplace_back(7.5 + 1.5 * std::cos(a), 5.0 + 1.5 * std::sin(a), 10.0);
  }
  session.history().apply("add cut path", [&](Plan& plan) { plan.entities.push_back(plug); });
  EXPECT_EQ(session.scene().polylines.size(), 1u);
  // The osteotomy has no kerf, and a path needs one: the cut is refused, the plan unchanged.
  const std::string before = formatPlan(session.history().plan());
  EXPECT_FALSE(session.cutAlong("cut-path-3"));
  EXPECT_NE(session.cutProblem().find("kerf"), std::string::npos) << session.cutProblem();
  EXPECT_EQ(formatPlan(session.history().plan()), before);
  EXPECT_EQ(session.scene().meshes.size(), 2u);
  session.history().apply("kerf", [](Plan& plan) { std::get<OsteotomyProduct>(plan.products[0]).kerfMm = 0.5; });
  ASSERT_TRUE(session.cutAlong("cut-path-3")) << session.cutProblem();
  EXPECT_FALSE(session.cutAlong("cut-path-3"));  // already cut
  EXPECT_EQ(std::get<OsteotomyProduct>(session.history().plan().products[0]).paths, std::vector<std::string>{"cut-path-3"});
  // The left block, the right block with a hole and the plug at least (the saw's direction, averaged
  // over 6 mm on a 10 mm cube, leans toward the near side face, and may take a corner off too).
  EXPECT_GE(session.scene().meshes.size(), 3u);
  ASSERT_TRUE(session.history().undo());
  EXPECT_EQ(session.scene().meshes.size(), 2u);
}

}  // namespace
}  // namespace calvaria::interaction
