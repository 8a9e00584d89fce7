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

TEST_F(EditingSessionTest, SegmentsAreNamedShownMovedAndPutBackByUndo) {
  EditingSession session(planFile_, loadPlan(planFile_));
  // The left block had no entity: it gets one, as one step.
  ASSERT_EQ(session.history().stepNames().size(), 2u);
  EXPECT_EQ(session.history().stepNames()[1], "name the segments");
  const Entity* added = session.history().plan().findEntity("bone-segment-3");
  ASSERT_NE(added, nullptr);
  EXPECT_LT(std::get<BoneSegmentEntity>(*added).seed.x(), 5.0);
  EXPECT_EQ(session.scene().meshes.size(), 2u);
  EXPECT_EQ(session.scene().planes.size(), 1u);  // the cutting plane, drawn

  // Drag the right block 10 mm up along z, grabbed on its +x face.
  MoveSegmentTool tool;
  tool.setConstraint(MoveMode::Translate, Eigen::Vector3d::UnitZ());
  const auto event = [](PointerAction action, double z) {
    PointerEvent e;
    e.action = action, e.origin = Eigen::Vector3d(40.0, 5.0, z), e.direction = -Eigen::Vector3d::UnitX(), e.buttons = button::kPrimary;
    return e;
  };
  tool.handle(event(PointerAction::Press, 5.0), session.toolContext());
  ASSERT_TRUE(tool.grabbing());
  tool.handle(event(PointerAction::Drag, 15.0), session.toolContext());
  tool.handle(event(PointerAction::Release, 15.0), session.toolContext());
  const auto movedMesh = [&] {
    for (const render::SceneMesh& mesh : session.scene().meshes)
      if (mesh.name == "bone-segment-2") return mesh.transform;
    return glm::mat4(0.0f);
  };
  EXPECT_NEAR(movedMesh()[3][2], 10.0f, 1e-4f);
  const auto picked = session.index().pick(Eigen::Vector3d(40.0, 5.0, 15.0), -Eigen::Vector3d::UnitX());
  ASSERT_TRUE(picked);
  EXPECT_NEAR(picked->position.x(), 10.0, 1e-5);

  // Undo: the drawn block and the picked one are back.
  ASSERT_TRUE(session.history().undo());
  EXPECT_NEAR(movedMesh()[3][2], 0.0f, 1e-6f);
  EXPECT_FALSE(session.index().pick(Eigen::Vector3d(40.0, 5.0, 15.0), -Eigen::Vector3d::UnitX()));
  ASSERT_TRUE(session.history().redo());
  EXPECT_NEAR(movedMesh()[3][2], 10.0f, 1e-4f);

  // Every step was autosaved; saving writes the plan and drops the autosave.
  EXPECT_TRUE(fs::exists(autosavePath(planFile_)));
  session.save();
  EXPECT_FALSE(fs::exists(autosavePath(planFile_)));
  const Plan saved = loadPlan(planFile_);
  EXPECT_NEAR(std::get<BoneSegmentEntity>(*saved.findEntity("bone-segment-2")).translation.z(), 10.0, 0.01);
  // Reopened, the saved plan needs no new names and shows the block where it was left.
  EditingSession reopened(planFile_, saved);
  EXPECT_EQ(reopened.history().stepNames().size(), 1u);
}

}  // namespace
}  // namespace calvaria::interaction
