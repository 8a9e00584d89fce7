// The tools driven by scripted pointer events, headless: three clicks make the cutting plane through
// them, points along a cut make the plane perpendicular to the bone, a segment dragged 10 mm along
// an axis moves 10 mm (snapped, in the plan and in the index), a rotation snaps to whole degrees,
// Escape undoes a drag, and undo gives back the plan exactly. Tolerances in mm and degrees.
#include <gtest/gtest.h>

#include "calvaria/interaction/cut_path_tool.hpp"
#include "calvaria/interaction/cutting_plane_tool.hpp"
#include "calvaria/interaction/hand_grab.hpp"
#include "calvaria/interaction/marker_tool.hpp"
#include "calvaria/interaction/measure_tool.hpp"
#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/interaction/plan_history.hpp"
#include "calvaria/interaction/screw_tool.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "pointer_events.hpp"

namespace calvaria::interaction {
namespace {

constexpr ObjectId kSkull = 1, kSegment = 2;

Plan emptyPlan() {
  Plan plan;
  plan.id = "tools-test";
  plan.date = "2026-12-13";
  return plan;
}

using testing::pointer;

// A click on the surface point seen from `outside` toward `target`.
PointerEvent click(const Eigen::Vector3d& outside, const Eigen::Vector3d& target) {
  return pointer(PointerAction::Press, outside, target - outside);
}

TEST(CuttingPlaneTool, ThreeClicksOnTheBoneMakeThePlaneThroughThem) {
  PlanHistory history(emptyPlan());
  SceneIndex index;
  index.addMesh(kSkull, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 64, 128)), layer::kBone);
  ToolContext context{history, index, {}, {}, {}, {}};
  CuttingPlaneTool tool;
  // Three points on the sphere at height z = 20, seen from outside along the radius.
  for (const double degrees : {0.0, 100.0, 220.0}) {
    const double a = degrees * EIGEN_PI / 180.0;
    const Eigen::Vector3d target(std::sqrt(50.0 * 50.0 - 400.0) * std::cos(a), std::sqrt(50.0 * 50.0 - 400.0) * std::sin(a), 20.0);
    tool.handle(click(3.0 * target, target), context);
  }
  const Plan& plan = history.plan();
  ASSERT_EQ(plan.entities.size(), 1u);
  const auto& cutting = std::get<CuttingPlaneEntity>(plan.entities[0]);
  EXPECT_EQ(cutting.id, "cutting-plane-1");
  EXPECT_NEAR(std::abs(cutting.plane.normal.z()), 1.0, 1e-4);
  EXPECT_NEAR(cutting.plane.point.z(), 20.0, 0.1);  // the clicked points lie on the faceted sphere
  EXPECT_EQ(history.stepNames().size(), 2u);
  EXPECT_TRUE(tool.points().empty());
  // A click beside the bone adds nothing and says so.
  tool.handle(click(Eigen::Vector3d(200.0, 200.0, 0.0), Eigen::Vector3d(300.0, 200.0, 0.0)), context);
  EXPECT_TRUE(tool.points().empty());
  EXPECT_EQ(tool.status(), "no bone under the pointer");
}

TEST(CuttingPlaneTool, PointsAlongACutGiveThePlanePerpendicularToTheBone) {
  PlanHistory history(emptyPlan());
  SceneIndex index;
  index.addMesh(kSkull, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 128, 256)), layer::kBone);
  ToolContext context{history, index, {}, {}, {}, {}};
  CuttingPlaneTool tool(CuttingPlaneMethod::PerpendicularToBone);
  // Five points along a great circle tilted 30° about x: the plane of that circle stands
  // perpendicular to the sphere (it contains the centre), normal (0, -sin 30°, cos 30°).
  const Eigen::Vector3d normal(0.0, -0.5, std::sqrt(3.0) / 2.0);
  const Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = normal.cross(u);
  EXPECT_FALSE(tool.finish(context));  // nothing clicked yet
  for (const double degrees : {-40.0, -20.0, 0.0, 20.0, 40.0}) {
    const double a = degrees * EIGEN_PI / 180.0;
    const Eigen::Vector3d target = 50.0 * (std::cos(a) * u + std::sin(a) * v);
    tool.handle(click(2.0 * target, target), context);
  }
  ASSERT_EQ(tool.points().size(), 5u);
  const std::optional<std::string> id = tool.finish(context);
  ASSERT_TRUE(id);
  const auto& cutting = std::get<CuttingPlaneEntity>(*history.plan().findEntity(*id));
  // The picked normals are the facets' (each up to 0.7° off the sphere's here), and the plane must
  // stand perpendicular to their mean: within 0.5° and 0.3 mm of the circle's plane.
  EXPECT_LT(std::acos(std::min(1.0, std::abs(cutting.plane.normal.dot(normal)))) * 180.0 / EIGEN_PI, 0.5);
  EXPECT_NEAR(cutting.plane.signedDistance(Eigen::Vector3d::Zero()), 0.0, 0.3);
}

// Points clicked on a sphere along a circle at height z = 30: a click back on the first closes the
// path and adds it as one step; an open path is added by finish; Escape drops the points.
TEST(CutPathTool, ClicksAlongTheBoneMakeAPathAndAClickOnTheFirstClosesIt) {
  PlanHistory history(emptyPlan());
  SceneIndex index;
  index.addMesh(kSkull, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 64, 128)), layer::kBone);
  ToolContext context{history, index, {}, {}, {}, {}};
  CutPathTool tool;
  const double r = std::sqrt(50.0 * 50.0 - 900.0);
  const auto onCircle = [&](double degrees) {
    const double a = degrees * EIGEN_PI / 180.0;
    return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 30.0);
  };
  for (const double degrees : {0.0, 90.0, 180.0, 270.0}) tool.handle(click(3.0 * onCircle(degrees), onCircle(degrees)), context);
  EXPECT_EQ(tool.points().size(), 4u);
  EXPECT_TRUE(history.plan().entities.empty());
  // Back on the first point, 2 mm beside it: the path closes.
  const Eigen::Vector3d nearFirst = onCircle(2.0 / r * 180.0 / EIGEN_PI);
  tool.handle(click(3.0 * nearFirst, nearFirst), context);
  ASSERT_EQ(history.plan().entities.size(), 1u);
  const auto& closed = std::get<CutPathEntity>(history.plan().entities[0]);
  EXPECT_EQ(closed.id, "cut-path-1");
  EXPECT_TRUE(closed.closed);
  ASSERT_EQ(closed.points.size(), 4u);
  EXPECT_NEAR((closed.points[1] - onCircle(90.0)).norm(), 0.0, 0.2);  // on the faceted sphere
  EXPECT_TRUE(tool.points().empty());
  // An open path of two points, by finish; a third path dropped by Escape.
  EXPECT_FALSE(tool.finish(context));
  tool.handle(click(3.0 * onCircle(10.0), onCircle(10.0)), context);
  tool.handle(click(3.0 * onCircle(60.0), onCircle(60.0)), context);
  const std::optional<std::string> open = tool.finish(context);
  ASSERT_TRUE(open);
  EXPECT_FALSE(std::get<CutPathEntity>(*history.plan().findEntity(*open)).closed);
  tool.handle(click(3.0 * onCircle(10.0), onCircle(10.0)), context);
  tool.cancel(context);
  EXPECT_TRUE(tool.points().empty());
  EXPECT_EQ(history.plan().entities.size(), 2u);
  EXPECT_TRUE(history.undo());
  EXPECT_EQ(history.plan().entities.size(), 1u);
}

// A closed path of twelve points on the sphere (a plate's outline), edited with the same tool: a
// press on a point and a drag move it along the bone (one step), a press without moving makes none,
// Shift+click beside a stretch puts a point there, Ctrl+click deletes one (a closed path keeps its
// last three); undo takes each back.
TEST(CutPathTool, APathsPointsAreDraggedDeletedAndAdded) {
  PlanHistory history(emptyPlan());
  SceneIndex index;
  index.addMesh(kSkull, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 64, 128)), layer::kBone);
  ToolContext context{history, index, {}, {}, {}, {}};
  const double r = std::sqrt(50.0 * 50.0 - 900.0);
  const auto onCircle = [&](double degrees, double z = 30.0) {
    const double a = degrees * EIGEN_PI / 180.0, across = std::sqrt(50.0 * 50.0 - z * z);
    return Eigen::Vector3d(across * std::cos(a), across * std::sin(a), z);
  };
  history.apply("outlines", [&](Plan& plan) {
    std::vector<Eigen::Vector3d> twelve, three;
    for (int k = 0; k < 12; ++k) twelve.push_back(onCircle(30.0 * k));
    for (int k = 0; k < 3; ++k) three.push_back(onCircle(120.0 * k, -30.0));
    plan.entities.push_back(CutPathEntity{"cut-path-1", "", twelve, true});
    plan.entities.push_back(CutPathEntity{"cut-path-2", "", three, true});
  });
  const auto points = [&](const char* id) { return std::get<CutPathEntity>(*history.plan().findEntity(id)).points; };
  const auto press = [&](const Eigen::Vector3d& at, std::uint32_t modifiers = 0) {
    return pointer(PointerAction::Press, 3.0 * at, -at, modifiers);
  };
  CutPathTool tool;
  // Point 4 (90°) dragged up to z = 35, grabbed 1.5 mm beside it.
  tool.handle(press(onCircle(90.0 + 1.5 / r * 180.0 / EIGEN_PI)), context);
  ASSERT_TRUE(tool.dragging());
  tool.handle(pointer(PointerAction::Drag, 3.0 * onCircle(90.0, 32.0), -onCircle(90.0, 32.0)), context);
  tool.handle(pointer(PointerAction::Drag, 3.0 * onCircle(90.0, 35.0), -onCircle(90.0, 35.0)), context);
  tool.handle(pointer(PointerAction::Release, 3.0 * onCircle(90.0, 35.0), -onCircle(90.0, 35.0)), context);
  EXPECT_FALSE(tool.dragging());
  EXPECT_NEAR((points("cut-path-1")[3] - onCircle(90.0, 35.0)).norm(), 0.0, 0.3);  // on the faceted sphere
  EXPECT_EQ(history.stepNames().back(), "move point 4 of cut-path-1");
  EXPECT_TRUE(tool.points().empty());  // no new path begun
  // A press on a point without moving it: no step.
  const std::size_t steps = history.stepNames().size();
  tool.handle(press(onCircle(180.0)), context);
  tool.handle(pointer(PointerAction::Release, 3.0 * onCircle(180.0), -onCircle(180.0)), context);
  EXPECT_EQ(history.stepNames().size(), steps);
  // Shift+click half way between points 7 (180°) and 8 (210°): a new eighth point there.
  tool.handle(press(onCircle(195.0), modifier::kShift), context);
  ASSERT_EQ(points("cut-path-1").size(), 13u);
  EXPECT_NEAR((points("cut-path-1")[7] - onCircle(195.0)).norm(), 0.0, 0.3);
  // Ctrl+click deletes it again; the three-point path keeps its points.
  tool.handle(press(onCircle(195.0), modifier::kControl), context);
  EXPECT_EQ(points("cut-path-1").size(), 12u);
  tool.handle(press(onCircle(120.0, -30.0), modifier::kControl), context);
  EXPECT_EQ(points("cut-path-2").size(), 3u);
  EXPECT_NE(tool.status().find("keeps its last 3 points"), std::string::npos) << tool.status();
  EXPECT_TRUE(history.undo());  // the deletion
  EXPECT_EQ(points("cut-path-1").size(), 13u);
  EXPECT_TRUE(history.undo());  // the added point
  EXPECT_TRUE(history.undo());  // the move
  EXPECT_EQ(points("cut-path-1").size(), 12u);
  EXPECT_NEAR((points("cut-path-1")[3] - onCircle(90.0)).norm(), 0.0, 1e-9);
}

// Markers of the plan's implant design on a sphere: a click places one of the tool's kind, a drag
// moves it along the surface (one step, the id kept), a click on it without moving makes no step,
// Ctrl+click deletes it; undo brings it back. The markers are balls of the index, as the session
// puts them there.
TEST(MarkerTool, PlacesDragsAlongTheSurfaceAndDeletesMarkers) {
  Plan plan = emptyPlan();
  ImplantDesignEntity design;
  design.id = "implant-design-1";
  design.skull = "skull";
  plan.entities.push_back(design);
  PlanHistory history(plan);
  SceneIndex index;
  index.addMesh(kSkull, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 64, 128)), layer::kBone);
  ToolContext context{history, index, {}, {}, {}, {}};
  const auto showMarkers = [&] {
    std::vector<PickSphere> balls;
    std::vector<MarkerRef> refs;
    for (const ImplantMarker& m : std::get<ImplantDesignEntity>(history.plan().entities[0]).markers)
      balls.push_back({m.position, 1.5}), refs.push_back({"implant-design-1", m.id});
    constexpr ObjectId kMarkers = 99;
    if (balls.empty()) {
      if (index.contains(kMarkers)) index.remove(kMarkers);
    } else {
      index.addSpheres(kMarkers, balls, layer::kMarker);
    }
    context.markersOfObject = {{kMarkers, refs}};
  };
  const auto markers = [&] { return std::get<ImplantDesignEntity>(history.plan().entities[0]).markers; };
  MarkerTool tool(MarkerKind::Edge, MarkerSide::Inside);
  const Eigen::Vector3d top(0.0, 0.0, 50.0);
  tool.handle(click(top + Eigen::Vector3d(0, 0, 100), top), context);
  ASSERT_EQ(markers().size(), 1u);
  const ImplantMarker placed = markers()[0];
  EXPECT_EQ(placed.kind, MarkerKind::Edge);
  EXPECT_EQ(placed.side, MarkerSide::Inside);
  EXPECT_NEAR(placed.position.z(), 50.0, 0.1);
  showMarkers();
  // Drag it 30° down the sphere toward +x: it follows the surface.
  const Eigen::Vector3d origin = top + Eigen::Vector3d(0, 0, 100);
  tool.handle(pointer(PointerAction::Press, origin, top - origin), context);
  const Eigen::Vector3d lower(50.0 * std::sin(EIGEN_PI / 6), 0.0, 50.0 * std::cos(EIGEN_PI / 6));
  tool.handle(pointer(PointerAction::Drag, 3.0 * lower, -lower), context);
  tool.handle(pointer(PointerAction::Release, 3.0 * lower, -lower), context);
  ASSERT_EQ(markers().size(), 1u);
  EXPECT_EQ(markers()[0].id, placed.id);
  EXPECT_NEAR((markers()[0].position - lower).norm(), 0.0, 0.3);  // on the faceted sphere
  EXPECT_EQ(history.stepNames().size(), 3u);                      // opened, add, move
  showMarkers();
  // A click on it that does not move it adds no step.
  tool.handle(pointer(PointerAction::Press, 3.0 * lower, -lower), context);
  tool.handle(pointer(PointerAction::Release, 3.0 * lower, -lower), context);
  EXPECT_EQ(history.stepNames().size(), 3u);
  // Ctrl+click deletes it; undo brings it back where it was dragged.
  PointerEvent remove = pointer(PointerAction::Press, 3.0 * lower, -lower);
  remove.modifiers = modifier::kControl;
  tool.handle(remove, context);
  EXPECT_TRUE(markers().empty());
  ASSERT_TRUE(history.undo());
  ASSERT_EQ(markers().size(), 1u);
  EXPECT_NEAR((markers()[0].position - lower).norm(), 0.0, 0.3);
}

// The plate's screw holes picked on a sphere of radius 50: a click puts one on the bone (dropping
// the spacing the plate had), a press on it drags it along the bone, Ctrl+click deletes it; each
// one step, and a click on a hole without moving it none. Without a plate nothing is added.
TEST(ScrewTool, PicksDragsAndDeletesThePlatesScrewHoles) {
  Plan plan = emptyPlan();
  PlanHistory bare(plan);
  SceneIndex index;
  index.addMesh(kSkull, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 64, 128)), layer::kBone);
  ScrewTool tool;
  const Eigen::Vector3d top(0.0, 0.0, 50.0), above = top + Eigen::Vector3d(0, 0, 100);
  {
    ToolContext context{bare, index, {}, {}, {}, {}};
    tool.handle(click(above, top), context);
    EXPECT_EQ(tool.status(), "the plan has no plate to put screw holes in");
  }
  PlateProduct product;
  product.id = "plate-1";
  product.design = "implant-design-1";
  product.file = "plate.stl";
  product.screwSpacingMm = 12.0;
  plan.products.push_back(product);
  PlanHistory history(plan);
  ToolContext context{history, index, {}, {}, {}, {}};
  const auto holes = [&] { return std::get<PlateProduct>(history.plan().products[0]).screwPositions; };
  tool.handle(click(above, top), context);
  ASSERT_EQ(holes().size(), 1u);
  EXPECT_NEAR(holes()[0].z(), 50.0, 0.1);
  EXPECT_FALSE(std::get<PlateProduct>(history.plan().products[0]).screwSpacingMm);  // picked ones instead
  EXPECT_NE(tool.status().find("proposed along the overlap are gone"), std::string::npos) << tool.status();
  // A second one 20° down toward +y, then the first dragged 30° toward +x.
  const Eigen::Vector3d side(0.0, 50.0 * std::sin(EIGEN_PI / 9), 50.0 * std::cos(EIGEN_PI / 9));
  tool.handle(click(3.0 * side, side), context);
  ASSERT_EQ(holes().size(), 2u);
  const Eigen::Vector3d lower(50.0 * std::sin(EIGEN_PI / 6), 0.0, 50.0 * std::cos(EIGEN_PI / 6));
  tool.handle(pointer(PointerAction::Press, above, top - above), context);
  EXPECT_TRUE(tool.dragging());
  tool.handle(pointer(PointerAction::Drag, 3.0 * lower, -lower), context);
  tool.handle(pointer(PointerAction::Release, 3.0 * lower, -lower), context);
  ASSERT_EQ(holes().size(), 2u);
  EXPECT_NEAR((holes()[0] - lower).norm(), 0.0, 0.3);
  EXPECT_NEAR((holes()[1] - side).norm(), 0.0, 0.3);
  EXPECT_EQ(history.stepNames().size(), 4u);  // opened, add, add, move
  tool.handle(pointer(PointerAction::Press, 3.0 * lower, -lower), context);
  tool.handle(pointer(PointerAction::Release, 3.0 * lower, -lower), context);
  EXPECT_EQ(history.stepNames().size(), 4u);
  PointerEvent remove = pointer(PointerAction::Press, 3.0 * side, -side);
  remove.modifiers = modifier::kControl;
  tool.handle(remove, context);
  ASSERT_EQ(holes().size(), 1u);
  EXPECT_NEAR((holes()[0] - lower).norm(), 0.0, 0.3);
  ASSERT_TRUE(history.undo());
  EXPECT_EQ(holes().size(), 2u);
}

// Measurements on a sphere of radius 50: two clicks at the poles of a quarter circle give 70.71 mm
// (the chord, 50·√2), three clicks the angle at the middle one, one click the distance to the
// nearest reference point; each is one step and its label says the value.
TEST(MeasureTool, DistancesAnglesAndDistancesToAReferencePoint) {
  Plan plan = emptyPlan();
  plan.entities.push_back(ReferencePoint{"reference-point-1", "Vertex", Eigen::Vector3d(0.0, 0.0, 50.0)});
  plan.entities.push_back(ReferencePoint{"reference-point-2", "Far", Eigen::Vector3d(0.0, 0.0, -50.0)});
  plan.nextEntityNumber = 3;
  PlanHistory history(plan);
  SceneIndex index;
  index.addMesh(kSkull, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 128, 256)), layer::kBone);
  ToolContext context{history, index, {}, {}, {}, {}};
  const Eigen::Vector3d x(50, 0, 0), y(0, 50, 0), z(0, 0, 50);
  MeasureTool distance(MeasurementKind::Distance);
  distance.handle(click(3.0 * x, x), context);
  EXPECT_EQ(distance.points().size(), 1u);
  distance.handle(click(3.0 * z, z), context);
  const auto& measured = std::get<MeasurementEntity>(history.plan().entities.back());
  EXPECT_EQ(measured.id, "measurement-3");
  EXPECT_NEAR(measurementValue(measured), 50.0 * std::sqrt(2.0), 0.05);
  EXPECT_EQ(measurementText(measured, history.plan()), "70.7 mm");
  MeasureTool angle(MeasurementKind::Angle);
  for (const Eigen::Vector3d& p : {x, z, y}) angle.handle(click(3.0 * p, p), context);
  // The triangle of three orthogonal poles is equilateral: 60° at every corner.
  EXPECT_NEAR(measurementValue(std::get<MeasurementEntity>(history.plan().entities.back())), 60.0, 0.1);
  EXPECT_EQ(measurementText(std::get<MeasurementEntity>(history.plan().entities.back()), history.plan()), "60.0 deg");
  MeasureTool toReference(MeasurementKind::ToReference);
  toReference.handle(click(3.0 * y, y), context);
  const auto& landmark = std::get<MeasurementEntity>(history.plan().entities.back());
  EXPECT_EQ(landmark.reference, "reference-point-1");  // the nearer of the two (both 70.7 mm: the first wins)
  EXPECT_NEAR(measurementValue(landmark, Eigen::Vector3d(0, 0, 50)), 50.0 * std::sqrt(2.0), 0.05);
  EXPECT_EQ(measurementText(landmark, history.plan()), "to Vertex 70.7 mm");
  EXPECT_EQ(history.stepNames().size(), 4u);
  // The plan reads back with its measurements.
  const Plan back = parsePlan(formatPlan(history.plan()), "measured.json");
  EXPECT_EQ(formatPlan(back), formatPlan(history.plan()));
}

// The cube [0, 10]³ as bone segment "bone-segment-1" of the plan.
class MoveSegment : public ::testing::Test {
 protected:
  void SetUp() override {
    Plan plan = emptyPlan();
    BoneSegmentEntity segment;
    segment.id = "bone-segment-1";
    segment.name = "block";
    segment.osteotomy = "cut";
    segment.seed = Eigen::Vector3d(5.0, 5.0, 5.0);
    plan.entities.push_back(segment);
    plan.nextEntityNumber = 2;
    history_.emplace(plan);
    index_.addMesh(kSegment, std::make_shared<const SurfaceIndex>(sphereMesh(Eigen::Vector3d(5.0, 5.0, 5.0), 5.0, 32, 64)), layer::kBone);
    context_.emplace(ToolContext{*history_, index_, {{kSegment, "bone-segment-1"}}, {}, {}, {}});
  }
  const BoneSegmentEntity& segment() const { return std::get<BoneSegmentEntity>(history_->plan().entities[0]); }

  std::optional<PlanHistory> history_;
  SceneIndex index_;
  std::optional<ToolContext> context_;
};

TEST_F(MoveSegment, DraggingTenMillimetresAlongAnAxisMovesTheSegmentTenMillimetresAsOneStep) {
  const std::string before = formatPlan(history_->plan());
  MoveSegmentTool tool;
  tool.setConstraint(MoveMode::Translate, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(5.0, 5.0, 50.0), down), *context_);  // grabs the top at (5, 5, 10)
  ASSERT_TRUE(tool.grabbing());
  for (int step = 1; step <= 20; ++step)  // a drag of many frames, ending 10.3 mm along x: snapped to 10
    tool.handle(pointer(PointerAction::Drag, Eigen::Vector3d(5.0 + 0.515 * step, 5.0, 50.0), down), *context_);
  EXPECT_NEAR(tool.displacement()->millimetres, 10.0, 1e-9);
  tool.handle(pointer(PointerAction::Release, Eigen::Vector3d(15.3, 5.0, 50.0), down), *context_);
  EXPECT_NEAR((segment().translation - Eigen::Vector3d(10.0, 0.0, 0.0)).norm(), 0.0, 0.01);
  EXPECT_NEAR(segment().rotation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  // The index moved with it: the moved ball is met where it now is, no longer where it was.
  const auto hit = index_.pick(Eigen::Vector3d(15.0, 5.0, 50.0), down);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->position.z(), 10.0, 0.05);
  // The whole drag is one step; undo gives back the plan exactly, redo the move.
  ASSERT_EQ(history_->stepNames().size(), 2u);
  EXPECT_EQ(history_->stepNames()[1], "move block");
  ASSERT_TRUE(history_->undo());
  EXPECT_EQ(formatPlan(history_->plan()), before);
  ASSERT_TRUE(history_->redo());
  EXPECT_NEAR(segment().translation.x(), 10.0, 0.01);
}

TEST_F(MoveSegment, ARotationAboutAnAxisThroughThePivotSnapsToWholeDegreesAndShiftDragsFreely) {
  MoveSegmentTool tool;
  tool.setConstraint(MoveMode::Rotate, Eigen::Vector3d::UnitZ());
  // Grab the ball's side at (10, 5, 5) from +x; the pointer then swings round the pivot in the
  // horizontal plane seen from above.
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(40.0, 5.0, 5.0), -Eigen::Vector3d::UnitX()), *context_);
  ASSERT_TRUE(tool.grabbing());
  const Eigen::Vector3d pivot(10.0, 5.0, 5.0);
  const auto swing = [&](double degrees, std::uint32_t modifiers) {
    const double a = degrees * EIGEN_PI / 180.0;
    const Eigen::Vector3d at = pivot + 30.0 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    tool.handle(pointer(PointerAction::Drag, at + Eigen::Vector3d(0.0, 0.0, 40.0), -Eigen::Vector3d::UnitZ(), modifiers), *context_);
  };
  swing(30.4, 0);
  EXPECT_NEAR(tool.displacement()->degrees, 30.0, 1e-9);
  swing(30.4, modifier::kShift);
  EXPECT_NEAR(tool.displacement()->degrees, 30.4, 1e-6);
  swing(90.2, 0);
  tool.handle(pointer(PointerAction::Release, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ()), *context_);
  const Eigen::AngleAxisd turn(segment().rotation);
  EXPECT_NEAR(turn.angle() * 180.0 / EIGEN_PI, 90.0, 1e-9);
  EXPECT_NEAR(std::abs(turn.axis().z()), 1.0, 1e-9);
  // The pivot stays where it was: the segment turned about it (the picked point is the ideal pivot
  // to within the ray's float precision).
  EXPECT_NEAR((segment().pose() * pivot - pivot).norm(), 0.0, 1e-6);
}

TEST_F(MoveSegment, EscapeDuringADragPutsTheSegmentBackAndAddsNoStep) {
  MoveSegmentTool tool;
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(5.0, 5.0, 50.0), down), *context_);
  tool.handle(pointer(PointerAction::Drag, Eigen::Vector3d(12.0, 5.0, 50.0), down), *context_);
  EXPECT_NEAR(segment().translation.x(), 7.0, 1e-9);  // shown live during the drag
  tool.cancel(*context_);
  EXPECT_FALSE(tool.grabbing());
  EXPECT_EQ(segment().translation, Eigen::Vector3d::Zero());
  EXPECT_EQ(history_->stepNames().size(), 1u);
  EXPECT_NEAR(index_.pick(Eigen::Vector3d(5.0, 5.0, 50.0), down)->position.z(), 10.0, 0.05);
  // Pressing on nothing grabs nothing.
  tool.handle(pointer(PointerAction::Press, Eigen::Vector3d(100.0, 5.0, 50.0), down), *context_);
  EXPECT_FALSE(tool.grabbing());
}

// The headset's grip: the hand closed beside the ball takes it, the ball follows the hand's shift
// and turn (snapped to 1 mm and 1 degree), opening the hand keeps it as one undo step.
TEST_F(MoveSegment, AHandHoldsTheSegmentInSixDegreesOfFreedomAndOpeningKeepsOneStep) {
  const std::string before = formatPlan(history_->plan());
  HandGrab grab;
  const Eigen::Isometry3d handAtClose(Eigen::Translation3d(5.0, 5.0, 22.0));  // 12 mm above the ball's top
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  ASSERT_TRUE(grab.close(handAtClose, handAtClose.translation(), down, *context_));
  ASSERT_TRUE(grab.holding());
  EXPECT_EQ(context_->selection.entity, "bone-segment-1");
  const Eigen::Vector3d held = *grab.heldPoint();
  EXPECT_NEAR((held - Eigen::Vector3d(5.0, 5.0, 10.0)).norm(), 0.0, 0.05);  // the nearest bone, the top
  int ticks = 0;
  for (int step = 1; step <= 20; ++step) {  // over 20 frames: 10.3 mm along y and 5.4 degrees about z
    Eigen::Isometry3d hand = Eigen::Translation3d(0.0, 0.515 * step, 0.0) * handAtClose;
    hand = Eigen::Translation3d(hand.translation()) * Eigen::AngleAxisd(0.27 * step * EIGEN_PI / 180.0, Eigen::Vector3d::UnitZ()) *
           Eigen::Translation3d(-hand.translation()) * hand;
    if (grab.follow(hand, *context_)) ++ticks;
  }
  EXPECT_GE(ticks, 10);  // a tick for every mm or degree stepped (the haptic pulses)
  EXPECT_NEAR(grab.displacement()->millimetres, 10.0, 1e-9);
  EXPECT_NEAR(grab.displacement()->degrees, 5.0, 1e-9);
  EXPECT_NEAR((*grab.heldPoint() - (held + Eigen::Vector3d(0.0, 10.0, 0.0))).norm(), 0.0, 1e-9);
  grab.open(*context_);
  EXPECT_FALSE(grab.holding());
  // The held point moved 10 mm along y; the turn is 5 degrees about z through it.
  EXPECT_NEAR((segment().pose() * held - (held + Eigen::Vector3d(0.0, 10.0, 0.0))).norm(), 0.0, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(segment().rotation).angle() * 180.0 / EIGEN_PI, 5.0, 1e-9);
  EXPECT_NEAR(index_.pick(Eigen::Vector3d(5.0, 15.0, 50.0), down)->position.z(), 10.0, 0.1);
  ASSERT_EQ(history_->stepNames().size(), 2u);
  EXPECT_EQ(history_->stepNames()[1], "move block");
  ASSERT_TRUE(history_->undo());
  EXPECT_EQ(formatPlan(history_->plan()), before);
  index_.setPose(kSegment, segment().pose());  // as the editing session does after an undo
  // Far from the bone and pointing past it, the hand takes nothing.
  const Eigen::Isometry3d away(Eigen::Translation3d(100.0, 0.0, 0.0));
  EXPECT_FALSE(grab.close(away, away.translation(), Eigen::Vector3d::UnitX(), *context_));
  // Pointing at it from afar takes it; a cancel puts it back and adds no step.
  ASSERT_TRUE(grab.close(away, Eigen::Vector3d(5.0, 5.0, 100.0), down, *context_));
  grab.follow(Eigen::Translation3d(7.0, 0.0, 0.0) * away, *context_);
  EXPECT_NEAR(segment().translation.x(), 7.0, 1e-9);
  grab.cancel(*context_);
  EXPECT_EQ(segment().translation, Eigen::Vector3d::Zero());
  EXPECT_EQ(history_->stepNames().size(), 2u);
}

TEST(PlanHistory, EveryStepIsAutosavedBesideThePlanAndOfferedBackUntilThePlanIsSaved) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "calvaria_history_test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::filesystem::path planFile = folder / "case.plan.json";
  savePlan(emptyPlan(), planFile);
  EXPECT_FALSE(recoverableAutosave(planFile));
  {
    PlanHistory history(loadPlan(planFile), autosavePath(planFile));
    history.apply("add nasion", [](Plan& plan) { plan.entities.push_back(ReferencePoint{plan.newEntityId("reference-point"), "Nasion", {0.0, -90.0, 120.0}}); });
    // The session ends here without saving the plan (a crash).
  }
  const std::optional<Plan> recovered = recoverableAutosave(planFile);
  ASSERT_TRUE(recovered);
  ASSERT_EQ(recovered->entities.size(), 1u);
  EXPECT_EQ(std::get<ReferencePoint>(recovered->entities[0]).name, "Nasion");
  // Once the plan is saved as recovered, there is nothing more to offer.
  savePlan(*recovered, planFile);
  EXPECT_FALSE(recoverableAutosave(planFile));
  // A drag is never autosaved half-way; a new step after an undo drops the redo.
  PlanHistory history(loadPlan(planFile), autosavePath(planFile));
  history.apply("rename", [](Plan& plan) { plan.title = "first"; });
  ASSERT_TRUE(history.undo());
  history.apply("rename", [](Plan& plan) { plan.title = "second"; });
  EXPECT_FALSE(history.canRedo());
  EXPECT_EQ(history.plan().title, "second");
  EXPECT_THROW(history.update([](Plan&) {}), Error);
  EXPECT_TRUE(history.autosaveProblem().empty());
  // An autosave that cannot be written stops nothing: the step is made, and the problem is told.
  PlanHistory unwritable(loadPlan(planFile), folder / "case.plan.json" / "under_a_file.autosave");
  unwritable.apply("rename", [](Plan& plan) { plan.title = "third"; });
  EXPECT_EQ(unwritable.plan().title, "third");
  EXPECT_FALSE(unwritable.autosaveProblem().empty());
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace calvaria::interaction
