// A plan open for editing: the osteotomy's segments are cut from the plan and every one is named
// (one undo step), the scene shows them where the plan puts them, a drag with the move tool moves
// the drawn segment and the picked one, undo puts both back, and saving writes the plan and drops
// the autosave. Tolerances in mm.
#include <gtest/gtest.h>

#include "calvaria/interaction/adjust_plane_tool.hpp"
#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_from_scan.hpp"
#include "test_folder.hpp"

namespace calvaria::interaction {
namespace {

namespace fs = std::filesystem;

class EditingSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::freshTestFolder("calvaria_editing_session");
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
  // The path comes first among the lines drawn (the cutting plane's curves on the bone follow).
  ASSERT_FALSE(session.scene().polylines.empty());
  EXPECT_TRUE(session.scene().polylines[0].closed);
  EXPECT_GE(session.scene().polylines[0].points.size(), 8u);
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

// The length of the lines drawn where they lie in the plane x = `x` (within 1 µm).
double lengthOfLinesAt(const render::Scene& scene, float x) {
  double length = 0.0;
  for (const render::Polyline& line : scene.polylines) {
    bool onPlane = !line.points.empty();
    for (const glm::vec3& p : line.points) onPlane = onPlane && std::abs(p.x - x) < 1e-3f;
    if (!onPlane) continue;
    for (std::size_t k = 0; k + 1 < line.points.size(); ++k) length += glm::length(line.points[k + 1] - line.points[k]);
    if (line.closed) length += glm::length(line.points.front() - line.points.back());
  }
  return length;
}

float largestX(const render::SceneMesh& mesh) {
  float largest = -1e9f;
  for (const glm::vec3& p : mesh.mesh->positions) largest = std::max(largest, p.x);
  return largest;
}

// The osteotomy's plane dragged 2 mm along its normal with its gizmo: while the drag runs its curve
// on the bone follows it (a 10 mm square where x = 7) and the bone is not cut again; on release it
// is, once: the left segment now reaches x = 7. The selected segment keeps its selection through
// the new cut.
TEST_F(EditingSessionTest, ADraggedPlaneShowsItsCurveOnTheBoneLiveAndCutsAgainOnRelease) {
  EditingSession session(planFile_, loadPlan(planFile_));
  session.select("bone-segment-2");
  ToolContext& context = session.toolContext();
  ASSERT_NE(context.selection.object, 0u);
  ASSERT_TRUE(context.selection.pointOnObject);
  EXPECT_NEAR((*context.selection.pointOnObject - Eigen::Vector3d(7.5, 5.0, 5.0)).norm(), 0.0, 1e-9);  // the middle of its box
  const std::shared_ptr<const render::MeshData> before = session.scene().meshes[0].mesh;

  AdjustPlaneTool tool;
  const auto fromAbove = [](PointerAction action, double x) {
    PointerEvent e;
    e.action = action, e.origin = Eigen::Vector3d(x, 5.0, 40.0), e.direction = -Eigen::Vector3d::UnitZ(), e.buttons = button::kPrimary;
    return e;
  };
  tool.handle(fromAbove(PointerAction::Press, 20.0), context);  // on the normal's arrow (the plane is x = 5)
  ASSERT_TRUE(tool.dragging());
  tool.handle(fromAbove(PointerAction::Drag, 22.0), context);
  const render::Scene& dragging = session.scene();
  EXPECT_EQ(dragging.meshes[0].mesh, before);  // not cut again during the drag
  EXPECT_NEAR(lengthOfLinesAt(dragging, 7.0f), 40.0, 1e-3);
  tool.handle(fromAbove(PointerAction::Release, 22.0), context);
  const render::Scene& released = session.scene();
  ASSERT_EQ(released.meshes.size(), 2u);
  EXPECT_NE(released.meshes[0].mesh, before);
  float left = 1e9f, right = -1e9f;
  for (const render::SceneMesh& mesh : released.meshes) left = std::min(left, largestX(mesh)), right = std::max(right, largestX(mesh));
  EXPECT_NEAR(left, 7.0f, 1e-4f);
  EXPECT_NEAR(right, 10.0f, 1e-4f);
  EXPECT_EQ(context.selection.entity, "cutting-plane-1");  // the tool selected the plane it moved
  session.select("bone-segment-2");
  const std::optional<std::size_t> shown = session.sceneMeshOf(context.selection.object);
  ASSERT_TRUE(shown);
  EXPECT_EQ(session.scene().meshes[*shown].highlight, render::Highlight::Selected);
  EXPECT_NEAR(largestX(session.scene().meshes[*shown]), 10.0f, 1e-4f);
}

// A change after which the bone cannot be cut (a path on an osteotomy without a kerf) is undone by
// the session itself, which says why; the plan is as it was.
TEST_F(EditingSessionTest, AChangeThatTheBoneCannotBeCutAfterIsUndoneWithANotice) {
  EditingSession session(planFile_, loadPlan(planFile_));
  const std::string before = formatPlan(session.history().plan());
  session.history().apply("add a path to the cut", [](Plan& plan) {
    plan.entities.push_back(CutPathEntity{"cut-path-3", "", {{7.0, 4.0, 10.0}, {8.0, 6.0, 10.0}, {7.0, 6.0, 10.0}}, true});
    std::get<OsteotomyProduct>(plan.products[0]).paths.push_back("cut-path-3");
  });
  EXPECT_EQ(session.scene().meshes.size(), 2u);
  EXPECT_EQ(formatPlan(session.history().plan()), before);
  const std::string notice = session.takeNotice();
  EXPECT_NE(notice.find("not cut"), std::string::npos) << notice;
  EXPECT_TRUE(session.takeNotice().empty());  // said once
}

// A plan made from a scan (no mesh input): the session meshes its surface product and edits on it,
// an osteotomy of that product included.
TEST_F(EditingSessionTest, APlanFromAScanIsEditedOnItsMeshedSurface) {
  Volume ct;  // a ball of bone (1000 HU, radius 20 mm) in air, 2 mm voxels
  ct.size = {30, 30, 30};
  ct.spacing = Eigen::Vector3d(2.0, 2.0, 2.0);
  ct.origin = Eigen::Vector3d(-29.0, -29.0, -29.0);
  ct.type = ScalarType::Int16;
  ct.data.resize(ct.voxelCount() * 2);
  for (int k = 0; k < 30; ++k)
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 30; ++i) {
        const std::int16_t hu = ct.position(Eigen::Vector3d(i, j, k)).norm() < 20.0 ? 1000 : -1000;
        std::memcpy(ct.data.data() + 2 * ct.index(i, j, k), &hu, 2);
      }
  writeVolume(folder_ / "ball.nii.gz", ct);
  const fs::path planFile = folder_ / "scan.plan.json";
  PlanFromScanOptions options;
  options.date = "2026-12-18";
  options.targetTriangles = 0;
  Plan plan = planFromScan(planFile, folder_ / "ball.nii.gz", options).plan;
  ASSERT_NE(scanSurfaceOf(plan), nullptr);
  const std::string surface = scanSurfaceOf(plan)->id;
  {
    EditingSession session(planFile, plan);
    ASSERT_EQ(session.scene().meshes.size(), 1u);
    EXPECT_EQ(session.scene().meshes[0].name, surface);
    // The ball's surface, picked along -x: within a voxel of radius 20 mm.
    const std::optional<PickResult> hit = session.index().pick(Eigen::Vector3d(60, 0.5, 0.5), -Eigen::Vector3d::UnitX(), layer::kBone);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->position.x(), 20.0, 2.0);
  }
  // Cut in two by a plane through its middle.
  plan.entities.push_back(CuttingPlaneEntity{"cutting-plane-1", "", Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}});
  plan.nextEntityNumber = 2;
  OsteotomyProduct cut;
  cut.id = "halves", cut.input = surface, cut.file = "half.stl", cut.planes = {"cutting-plane-1"}, cut.kerfMm = 0.0;
  plan.products.push_back(cut);
  EditingSession session(planFile, plan);
  EXPECT_EQ(session.scene().meshes.size(), 2u);
}

}  // namespace
}  // namespace calvaria::interaction
