// The gizmo's handles and the tools that use them, headless: which handle a ray takes (arrows
// before rings, rings seen edge-on never), a segment dragged by its gizmo's arrow and ring moves
// and turns by the snapped amount about its pivot, typed numbers move it as one step (naming a
// piece no entity names yet), the select tool picks segments and markers, and the adjust plane
// tool moves a cutting plane along its normal and tilts it. Tolerances in mm and degrees.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "calvaria/interaction/adjust_plane_tool.hpp"
#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/interaction/select_tool.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "pointer_events.hpp"

namespace calvaria::interaction {
namespace {

constexpr ObjectId kBall = 2, kPiece = 3, kMarkers = 9;

using testing::pointer;

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / EIGEN_PI;
}

TEST(GizmoHandle, ArrowsComeBeforeRingsAndARingSeenEdgeOnIsNeverTaken) {
  render::Gizmo gizmo;  // at the origin, world axes, 30 mm arrows, rings of radius 24 mm
  gizmo.size = 30.0f;
  gizmo.rotate = true;
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  // From above: the y arrow, though the ring about x (seen edge-on) lies along it too.
  std::optional<GizmoHandle> handle = gizmoHandleUnderRay(gizmo, Eigen::Vector3d(0.0, 20.0, 50.0), down);
  ASSERT_TRUE(handle);
  EXPECT_EQ(handle->mode, MoveMode::Translate);
  EXPECT_EQ(handle->axis, 1);
  // Within the tolerance (8 % of the size: 2.4 mm) of the x arrow's tip, and beyond it.
  handle = gizmoHandleUnderRay(gizmo, Eigen::Vector3d(31.5, 1.5, 50.0), down);
  ASSERT_TRUE(handle);
  EXPECT_EQ(handle->axis, 0);
  EXPECT_FALSE(gizmoHandleUnderRay(gizmo, Eigen::Vector3d(20.0, 3.0, 50.0), down));
  // The ring about z, seen face-on from above, half way between the x and y arrows.
  const double r = render::kGizmoRingShare * 30.0 / std::sqrt(2.0);
  handle = gizmoHandleUnderRay(gizmo, Eigen::Vector3d(r, r, 50.0), down);
  ASSERT_TRUE(handle);
  EXPECT_EQ(handle->mode, MoveMode::Rotate);
  EXPECT_EQ(handle->axis, 2);
  // Without that ring, nothing there; without rotation, no rings at all.
  gizmo.ringMask = 0b011u;
  EXPECT_FALSE(gizmoHandleUnderRay(gizmo, Eigen::Vector3d(r, r, 50.0), down));
  gizmo.ringMask = 0b111u, gizmo.rotate = false;
  EXPECT_FALSE(gizmoHandleUnderRay(gizmo, Eigen::Vector3d(r, r, 50.0), down));
}

TEST(GizmoHandle, TheGizmoKeepsItsShareOfThePictureAtAnyDistance) {
  render::CameraView camera;
  camera.view = glm::mat4(1.0f);  // the eye at the origin looking down -z
  camera.projection = glm::mat4(0.0f);
  const float f = 1.0f / std::tan(0.5f * glm::radians(30.0f));
  camera.projection[0][0] = f, camera.projection[1][1] = f, camera.projection[2][3] = -1.0f;
  const double near = gizmoSizeFor(camera, Eigen::Vector3d(0.0, 0.0, -100.0), 0.2);
  EXPECT_NEAR(near, 0.2 * 2.0 * 100.0 * std::tan(0.5 * 30.0 * EIGEN_PI / 180.0), 1e-3);
  EXPECT_NEAR(gizmoSizeFor(camera, Eigen::Vector3d(0.0, 0.0, -300.0), 0.2), 3.0 * near, 1e-3);
}

// A ball of radius 5 about (5, 5, 5) as bone segment "bone-segment-1", a second ball about
// (40, 5, 5) that an osteotomy cut but no entity names yet, and two markers of a design.
class GizmoTools : public ::testing::Test {
 protected:
  void SetUp() override {
    Plan plan;
    plan.id = "gizmo-test";
    plan.date = "2026-12-14";
    BoneSegmentEntity segment;
    segment.id = "bone-segment-1";
    segment.name = "ball";
    segment.osteotomy = "cut";
    segment.seed = Eigen::Vector3d(5.0, 5.0, 5.0);
    plan.entities.push_back(segment);
    ImplantDesignEntity design;
    design.id = "implant-design-2";
    design.skull = "skull";
    design.markers = {ImplantMarker{"marker-3", MarkerKind::Edge, MarkerSide::Outside, Eigen::Vector3d(40.0, 5.0, 10.0)}};
    plan.entities.push_back(design);
    plan.entities.push_back(CuttingPlaneEntity{"cutting-plane-4", "", Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}});
    plan.nextEntityNumber = 5;
    history_.emplace(plan);
    index_.addMesh(kBall, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d(5.0, 5.0, 5.0), 5.0, 32, 64)), layer::kBone);
    index_.addMesh(kPiece, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d(40.0, 5.0, 5.0), 5.0, 32, 64)), layer::kBone);
    index_.addSpheres(kMarkers, {PickSphere{Eigen::Vector3d(40.0, 5.0, 10.0), 1.5}}, layer::kMarker);
    context_.emplace(ToolContext{*history_, index_, {{kBall, "bone-segment-1"}}, {{kPiece, UnnamedSegment{"cut", Eigen::Vector3d(40.0, 5.0, 5.0)}}},
                                 {{kMarkers, {MarkerRef{"implant-design-2", "marker-3"}}}}, {}});
  }
  const Plan& plan() const { return history_->plan(); }
  const BoneSegmentEntity& ball() const { return std::get<BoneSegmentEntity>(plan().entities[0]); }
  const Plane& plane() const { return std::get<CuttingPlaneEntity>(*plan().findEntity("cutting-plane-4")).plane; }

  std::optional<PlanHistory> history_;
  SceneIndex index_;
  std::optional<ToolContext> context_;
};

TEST_F(GizmoTools, TheSelectToolPicksSegmentsPiecesAndMarkersAndAClickOnNothingClears) {
  SelectTool tool;
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(5.0, 5.0, 50.0), down), *context_);
  EXPECT_EQ(context_->selection.object, kBall);
  EXPECT_EQ(context_->selection.entity, "bone-segment-1");
  ASSERT_TRUE(context_->selection.pointOnObject);
  EXPECT_NEAR((*context_->selection.pointOnObject - Eigen::Vector3d(5.0, 5.0, 10.0)).norm(), 0.0, 0.05);
  // The marker's ball is met before the bone it sits on.
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(40.0, 5.0, 50.0), down), *context_);
  EXPECT_EQ(context_->selection.entity, "implant-design-2");
  EXPECT_EQ(context_->selection.marker, "marker-3");
  EXPECT_EQ(selectionText(context_->selection), "marker-3 of implant-design-2");
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(40.0, 8.0, 50.0), down), *context_);
  EXPECT_EQ(context_->selection.object, kPiece);
  EXPECT_TRUE(context_->selection.entity.empty());  // a piece not named yet
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(100.0, 5.0, 50.0), down), *context_);
  EXPECT_TRUE(context_->selection.empty());
  EXPECT_EQ(history_->stepNames().size(), 1u);  // selecting changes nothing in the plan
}

TEST_F(GizmoTools, TheGizmosArrowMovesTheSelectedSegmentAlongItsAxisInWholeMillimetres) {
  MoveSegmentTool tool;
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  EXPECT_FALSE(tool.gizmo(*context_));  // nothing selected: no gizmo
  // A click on the top of the ball grabs it there and selects it: the gizmo stands at that point.
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(5.0, 5.0, 50.0), down), *context_);
  tool.handle(pointer(PointerAction::Release, Eigen::Vector3d(5.0, 5.0, 50.0), down), *context_);
  EXPECT_EQ(history_->stepNames().size(), 1u);  // a click moves nothing
  std::optional<render::Gizmo> gizmo = tool.gizmo(*context_);
  ASSERT_TRUE(gizmo);
  EXPECT_NEAR(glm::length(gizmo->origin - glm::vec3(5.0f, 5.0f, 10.0f)), 0.0f, 0.05f);
  // Hovering over the y arrow lights it; pressing there and dragging 12.3 mm along y moves 12 mm.
  tool.handle(pointer(PointerAction::Hover, Eigen::Vector3d(5.0, 25.0, 50.0), down), *context_);
  EXPECT_EQ(tool.gizmo(*context_)->activeAxis, 1);
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(5.0, 25.0, 50.0), down), *context_);
  ASSERT_TRUE(tool.grabbing());
  for (int step = 1; step <= 10; ++step)
    tool.handle(pointer(PointerAction::Drag, Eigen::Vector3d(5.0, 25.0 + 1.23 * step, 50.0), down), *context_);
  tool.handle(pointer(PointerAction::Release, Eigen::Vector3d(5.0, 37.3, 50.0), down), *context_);
  EXPECT_NEAR((ball().translation - Eigen::Vector3d(0.0, 12.0, 0.0)).norm(), 0.0, 0.01);
  EXPECT_EQ(history_->stepNames().size(), 2u);
  // The gizmo went with the segment, and the read-out says how far it is from where it was cut.
  EXPECT_NEAR(glm::length(tool.gizmo(*context_)->origin - glm::vec3(5.0f, 17.0f, 10.0f)), 0.0f, 0.05f);
  EXPECT_NEAR(displacementOf(ball().pose(), *context_->selection.pointOnObject).millimetres, 12.0, 0.01);
}

TEST_F(GizmoTools, TheGizmosRingTurnsTheSegmentAboutItsPivotInWholeDegrees) {
  MoveSegmentTool tool;
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ(), pivot(5.0, 5.0, 10.0);
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(5.0, 5.0, 50.0), down), *context_);
  tool.handle(pointer(PointerAction::Release, Eigen::Vector3d(5.0, 5.0, 50.0), down), *context_);
  const double radius = render::kGizmoRingShare * 30.0;
  const auto onRing = [&](double degrees) {
    const double a = degrees * EIGEN_PI / 180.0;
    return Eigen::Vector3d(pivot.x() + radius * std::cos(a), pivot.y() + radius * std::sin(a), 50.0);
  };
  tool.handle(pointer(PointerAction::Press, onRing(45.0), down), *context_);
  ASSERT_TRUE(tool.grabbing());
  tool.handle(pointer(PointerAction::Drag, onRing(60.0), down), *context_);
  tool.handle(pointer(PointerAction::Drag, onRing(75.4), down), *context_);
  EXPECT_NEAR(tool.displacement()->degrees, 30.0, 1e-9);
  tool.handle(pointer(PointerAction::Release, onRing(75.4), down), *context_);
  const Eigen::AngleAxisd turn(ball().rotation);
  EXPECT_NEAR(turn.angle() * 180.0 / EIGEN_PI, 30.0, 1e-6);
  EXPECT_NEAR(turn.axis().z(), 1.0, 1e-9);
  EXPECT_NEAR((ball().pose() * pivot - pivot).norm(), 0.0, 1e-6);  // about the gizmo's centre
}

TEST_F(GizmoTools, TypedNumbersMoveASegmentAsOneStepAndNameAPieceInThatStep) {
  const Eigen::Vector3d pivot(40.0, 5.0, 10.0);
  const Eigen::Isometry3d move = typedMove(Eigen::Vector3d(0.0, 0.0, 5.0), Eigen::Vector3d(0.0, 0.0, 90.0), pivot);
  EXPECT_NEAR((move * pivot - (pivot + Eigen::Vector3d(0.0, 0.0, 5.0))).norm(), 0.0, 1e-9);
  EXPECT_NEAR((move * Eigen::Vector3d(41.0, 5.0, 10.0) - Eigen::Vector3d(40.0, 6.0, 15.0)).norm(), 0.0, 1e-9);
  const std::optional<std::string> id = moveSegment(*context_, kPiece, move);
  ASSERT_TRUE(id);
  EXPECT_EQ(*id, "bone-segment-5");
  ASSERT_EQ(history_->stepNames().size(), 2u);
  EXPECT_EQ(history_->stepNames()[1], "move segment 5");
  const auto& named = std::get<BoneSegmentEntity>(*plan().findEntity("bone-segment-5"));
  EXPECT_NEAR((named.pose() * pivot - Eigen::Vector3d(40.0, 5.0, 15.0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(context_->entityOfObject.at(kPiece), "bone-segment-5");
  // The index moved with it: the ball's top is now 5 mm higher.
  EXPECT_NEAR(index_.pick(Eigen::Vector3d(40.0, 5.0, 50.0), -Eigen::Vector3d::UnitZ(), layer::kBone)->position.z(), 15.0, 0.05);
  // Undo takes the name and the move back in one step.
  ASSERT_TRUE(history_->undo());
  EXPECT_FALSE(plan().findEntity("bone-segment-5"));
  EXPECT_FALSE(moveSegment(*context_, 42, move));  // no such object
}

TEST_F(GizmoTools, TheAdjustPlaneToolMovesAPlaneAlongItsNormalAndTiltsIt) {
  AdjustPlaneTool tool;
  const std::optional<render::Gizmo> gizmo = tool.gizmo(*context_);  // the newest plane, none selected
  ASSERT_TRUE(gizmo);
  EXPECT_EQ(gizmo->ringMask, 0b011u);
  EXPECT_NEAR(glm::length(gizmo->axes[2] - glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f, 1e-6f);
  // From the side, the normal's arrow; dragged up 7.4 mm: the plane moves 7 mm along its normal.
  const Eigen::Vector3d alongMinusX = -Eigen::Vector3d::UnitX();
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(50.0, 0.0, 20.0), alongMinusX), *context_);
  ASSERT_TRUE(tool.dragging());
  EXPECT_EQ(context_->selection.entity, "cutting-plane-4");
  tool.handle(pointer(PointerAction::Drag, Eigen::Vector3d(50.0, 0.0, 27.4), alongMinusX), *context_);
  tool.handle(pointer(PointerAction::Release, Eigen::Vector3d(50.0, 0.0, 27.4), alongMinusX), *context_);
  EXPECT_NEAR((plane().point - Eigen::Vector3d(0.0, 0.0, 7.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(degreesBetween(plane().normal, Eigen::Vector3d::UnitZ()), 0.0, 1e-9);
  ASSERT_EQ(history_->stepNames().size(), 2u);
  EXPECT_EQ(history_->stepNames()[1], "move cutting-plane-4");
  // The ring about the second in-plane axis, seen face-on along it, swung 10.3°: a 10° tilt.
  const Eigen::Matrix3d axes = planeGizmoAxes(plane());
  const Eigen::Vector3d about = axes.col(1), centre = plane().point;
  const Eigen::Vector3d zero = axes.col(2), quarter = about.cross(zero);
  const double radius = render::kGizmoRingShare * 30.0;
  const auto onRing = [&](double degrees) {
    const double a = degrees * EIGEN_PI / 180.0;
    return Eigen::Vector3d(centre + radius * (std::cos(a) * zero + std::sin(a) * quarter) + 50.0 * about);
  };
  tool.handle(pointer(PointerAction::Press, onRing(45.0), -about), *context_);
  ASSERT_TRUE(tool.dragging());
  tool.handle(pointer(PointerAction::Drag, onRing(55.3), -about), *context_);
  tool.handle(pointer(PointerAction::Release, onRing(55.3), -about), *context_);
  EXPECT_NEAR(degreesBetween(plane().normal, Eigen::Vector3d::UnitZ()), 10.0, 1e-6);
  EXPECT_NEAR(plane().normal.dot(about), 0.0, 1e-9);               // tilted about that axis only
  EXPECT_NEAR((plane().point - centre).norm(), 0.0, 1e-9);         // about the plane's own point
  // Typed: 5 mm along the normal, then back by undo.
  const Plane typed = adjustedPlane(plane(), 5.0, 0.0, 0.0);
  ASSERT_TRUE(setCuttingPlane(*context_, "cutting-plane-4", typed));
  EXPECT_NEAR(plane().signedDistance(centre), -5.0, 1e-9);
  ASSERT_TRUE(history_->undo());
  EXPECT_NEAR((plane().point - centre).norm(), 0.0, 1e-12);
  // Escape during a drag puts the plane back and makes no step.
  const std::size_t steps = history_->stepNames().size();
  const Eigen::Vector3d onArrow = plane().point + 20.0 * plane().normal + 50.0 * Eigen::Vector3d::UnitX();
  tool.handle(pointer(PointerAction::Press, onArrow, alongMinusX), *context_);
  ASSERT_TRUE(tool.dragging());
  tool.handle(pointer(PointerAction::Drag, onArrow + 13.0 * plane().normal, alongMinusX), *context_);
  tool.cancel(*context_);
  EXPECT_NEAR((plane().point - centre).norm(), 0.0, 1e-12);
  EXPECT_EQ(history_->stepNames().size(), steps);
}

}  // namespace
}  // namespace calvaria::interaction
