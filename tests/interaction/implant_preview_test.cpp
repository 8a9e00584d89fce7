// The implant and plate previews, headless, on the egg-shaped skull with a 22 mm defect on its left side:
// designs come back from the background thread, a newer request overtakes an older one, a moved
// marker gives a new design on the template already fitted, and an editing session shows the
// design see-through with its template in the index for surface markers. Tolerances in mm.
#include <gtest/gtest.h>

#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/implant_preview.hpp"
#include "calvaria/interaction/marker_tool.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/plate_parameters.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria::interaction {
namespace {

namespace fs = std::filesystem;

const Eigen::Vector3d kDefectCentre(54.2, 10.0, 40.0);

std::shared_ptr<const TriMesh> defectiveEgg() {
  static const std::shared_ptr<const TriMesh> skull = [] {
    DefectSpec spec;
    spec.centre = kDefectCentre;
    spec.radius = 22.0;
    return std::make_shared<const TriMesh>(makeDefect(testing::eggSkull(), spec).defective);
  }();
  return skull;
}

// A fresh folder with the egg skull and a plan of it with one implant design (centre given).
Plan eggDesignPlan(const fs::path& folder, const std::string& id) {
  fs::remove_all(folder);
  fs::create_directories(folder);
  writeMesh(folder / "egg_with_defect.stl", *defectiveEgg());
  Plan plan;
  plan.id = id;
  plan.date = "2026-12-14";
  plan.inputs = {{"skull", InputKind::Mesh, "egg_with_defect.stl", std::nullopt}};
  ImplantDesignEntity design;
  design.id = "implant-design-1";
  design.skull = "skull";
  design.defectCentre = kDefectCentre;
  plan.entities.push_back(design);
  plan.nextEntityNumber = 2;
  return plan;
}

TEST(ImplantPreview, AMovedMarkerGivesANewDesignOnTheTemplateAlreadyFitted) {
  ImplantPreview preview;
  ImplantDesignOptions options;
  options.defectCentre = kDefectCentre;
  const std::uint64_t first = preview.request(defectiveEgg(), options, {"egg", {}, {}, {}, {}, {}});
  const PreviewResult proposed = preview.waitFor(first);
  ASSERT_TRUE(proposed.design) << proposed.problem;
  EXPECT_EQ(proposed.request, first);
  EXPECT_FALSE(proposed.templateReused);
  EXPECT_TRUE(isWatertight(proposed.design->solid.mesh));
  EXPECT_EQ(proposed.design->referenceMethod, ReferenceMethod::Mirror);
  EXPECT_FALSE(preview.take());  // taken by waitFor

  // A surface marker slid 2 mm across the defect, along the template.
  std::vector<ImplantMarker> markers = proposed.design->markers;
  const auto surface = std::find_if(markers.begin(), markers.end(), [](const ImplantMarker& m) { return m.kind == MarkerKind::Surface; });
  ASSERT_NE(surface, markers.end());
  const SurfaceIndex onTemplate(proposed.design->referenceMesh);
  surface->position = onTemplate.closestPoint(surface->position + 2.0 * proposed.design->patch.u)->point;
  options.markers = markers;
  // Two requests in a row: the newer one is the one answered.
  preview.request(defectiveEgg(), options, {"egg", {}, {}, {}, {}, {}});
  surface->position = onTemplate.closestPoint(surface->position + 1.0 * proposed.design->patch.v)->point;
  options.markers = markers;
  const std::uint64_t newest = preview.request(defectiveEgg(), options, {"egg", {}, {}, {}, {}, {}});
  const PreviewResult moved = preview.waitFor(newest);
  ASSERT_TRUE(moved.design) << moved.problem;
  EXPECT_EQ(moved.request, newest);
  EXPECT_TRUE(moved.templateReused);
  EXPECT_EQ(moved.design->referenceMethod, ReferenceMethod::Mirror);  // as first fitted
  EXPECT_TRUE(isWatertight(moved.design->solid.mesh));
  const auto placed = std::find_if(moved.design->markers.begin(), moved.design->markers.end(),
                                   [&](const ImplantMarker& m) { return m.id == surface->id; });
  ASSERT_NE(placed, moved.design->markers.end());
  EXPECT_NEAR((placed->position - surface->position).norm(), 0.0, 1e-9);
  // The same defect, so about the same implant: within 3 % of the first one's volume.
  EXPECT_NEAR(moved.design->solid.volume, proposed.design->solid.volume, 0.03 * proposed.design->solid.volume);
  EXPECT_FALSE(preview.busy());
}

TEST(ImplantPreview, AMarkerOffEverySurfaceIsAProblemNotACrash) {
  ImplantPreview preview;
  ImplantDesignOptions options;
  options.defectCentre = kDefectCentre;
  options.markers = std::vector<ImplantMarker>{{"marker-1", MarkerKind::Edge, MarkerSide::Outside, Eigen::Vector3d(500.0, 0.0, 0.0)}};
  const PreviewResult result = preview.waitFor(preview.request(defectiveEgg(), options, {"egg", {}, {}, {}, {}, {}}));
  EXPECT_FALSE(result.design);
  EXPECT_FALSE(result.problem.empty());
}

TEST(ImplantPreview, AnEditingSessionShowsTheDesignSeeThroughWithItsTemplateInTheIndex) {
  const fs::path folder = fs::temp_directory_path() / "calvaria_implant_preview_test";
  Plan plan = eggDesignPlan(folder, "preview");
  savePlan(plan, folder / "preview.plan.json");
  {
    EditingSession session(folder / "preview.plan.json", loadPlan(folder / "preview.plan.json"));
    session.waitForPreview();
    EXPECT_EQ(session.previewStatus().rfind("implant made in", 0), 0u) << session.previewStatus();
    const render::Scene& scene = session.scene();
    const auto implant = std::find_if(scene.meshes.begin(), scene.meshes.end(), [](const render::SceneMesh& m) { return m.name == "implant (preview)"; });
    ASSERT_NE(implant, scene.meshes.end());
    EXPECT_LT(implant->opacity, 1.0f);
    EXPECT_GT(implant->mesh->indices.size(), 300u);
    // Into the defect from outside: the template is met there, the bone is not.
    const Eigen::Vector3d outward = kDefectCentre.normalized();
    const Eigen::Vector3d from = kDefectCentre + 40.0 * outward;
    EXPECT_TRUE(session.index().pick(from, -outward, layer::kTemplate));
    const std::optional<PickResult> bone = session.index().pick(from, -outward, layer::kBone);
    EXPECT_TRUE(!bone || (bone->position - kDefectCentre).norm() > 3.0);  // at most the inner table far below

    // The proposed markers taken into the plan (one step), then one surface marker dragged 2 mm
    // along the template: a new design follows, with that marker where it was dropped.
    ASSERT_TRUE(session.takeProposedMarkers());
    EXPECT_FALSE(session.takeProposedMarkers());  // the design has markers now
    const auto& taken = std::get<ImplantDesignEntity>(*session.history().plan().findEntity("implant-design-1"));
    ASSERT_GT(taken.markers.size(), 20u);
    EXPECT_TRUE(taken.symmetryPlane);
    session.scene();
    session.waitForPreview();
    const auto surface = std::find_if(taken.markers.begin(), taken.markers.end(), [](const ImplantMarker& m) { return m.kind == MarkerKind::Surface; });
    ASSERT_NE(surface, taken.markers.end());
    const ImplantMarker grabbed = *surface;
    const std::shared_ptr<const render::MeshData> before = std::find_if(session.scene().meshes.begin(), session.scene().meshes.end(), [](const auto& m) {
      return m.name == "implant (preview)";
    })->mesh;
    MarkerTool tool(MarkerKind::Surface, MarkerSide::Outside);
    const Eigen::Vector3d side = outward.unitOrthogonal();
    const auto at = [&](PointerAction action, const Eigen::Vector3d& target) {
      PointerEvent e;
      e.action = action, e.origin = target + 40.0 * outward, e.direction = -outward, e.buttons = button::kPrimary;
      return e;
    };
    tool.handle(at(PointerAction::Press, grabbed.position), session.toolContext());
    ASSERT_TRUE(tool.dragging());
    tool.handle(at(PointerAction::Drag, grabbed.position + 1.0 * side), session.toolContext());
    session.scene();  // the viewer's frame: asks for a design during the drag
    tool.handle(at(PointerAction::Drag, grabbed.position + 2.0 * side), session.toolContext());
    tool.handle(at(PointerAction::Release, grabbed.position + 2.0 * side), session.toolContext());
    session.scene();
    session.waitForPreview();
    EXPECT_EQ(session.previewStatus().rfind("implant made in", 0), 0u) << session.previewStatus();
    const auto& moved = std::get<ImplantDesignEntity>(*session.history().plan().findEntity("implant-design-1"));
    const auto dropped = std::find_if(moved.markers.begin(), moved.markers.end(), [&](const ImplantMarker& m) { return m.id == grabbed.id; });
    ASSERT_NE(dropped, moved.markers.end());
    EXPECT_GT((dropped->position - grabbed.position).norm(), 1.0);
    const auto shownNow = std::find_if(session.scene().meshes.begin(), session.scene().meshes.end(), [](const auto& m) { return m.name == "implant (preview)"; });
    ASSERT_NE(shownNow, session.scene().meshes.end());
    EXPECT_NE(shownNow->mesh, before);
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace calvaria::interaction

// The plate's outline proposed from the design shown: a closed cut path on the egg's bone, a point
// every 5 mm round the defect, made the plate product's outline in one step; the plate made from it
// follows it, its overlap about the product's 8 mm. Without a plate product nothing is proposed.
namespace calvaria::interaction {
namespace {

TEST(ImplantPreview, AnEditingSessionProposesThePlatesOutlineAsACutPath) {
  const fs::path folder = fs::temp_directory_path() / "calvaria_plate_outline_test";
  Plan plan = eggDesignPlan(folder, "outline");
  savePlan(plan, folder / "no_plate.plan.json");
  {
    EditingSession session(folder / "no_plate.plan.json", loadPlan(folder / "no_plate.plan.json"));
    session.waitForPreview();
    EXPECT_FALSE(session.proposePlateOutline());
    EXPECT_NE(session.plateProblem().find("no plate product"), std::string::npos) << session.plateProblem();
  }
  PlateProduct plate;
  plate.id = "plate";
  plate.design = "implant-design-1";
  plate.file = "plate.stl";
  plate.overlapMm = 8.0;
  plate.sideOverlaps = {{PatientSide::Superior, 6.0}};
  plan.products.push_back(plate);
  savePlan(plan, folder / "plate.plan.json");
  EditingSession session(folder / "plate.plan.json", loadPlan(folder / "plate.plan.json"));
  session.waitForPreview();
  const std::size_t steps = session.history().stepNames().size();
  const std::optional<std::string> id = session.proposePlateOutline();
  ASSERT_TRUE(id) << session.plateProblem();
  EXPECT_EQ(session.history().stepNames().size(), steps + 1);
  const Plan& edited = session.history().plan();
  const auto& path = std::get<CutPathEntity>(*edited.findEntity(*id));
  EXPECT_TRUE(path.closed);
  const auto& outlined = std::get<PlateProduct>(edited.products.front());
  EXPECT_EQ(outlined.outline, *id);
  EXPECT_TRUE(outlined.sideOverlaps.empty());  // the outline sets the overlap now
  const SurfaceIndex bone(*defectiveEgg());
  ASSERT_GT(path.points.size(), 20u);
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    EXPECT_LT(bone.closestPoint(path.points[k])->distance, 0.05);
    EXPECT_LT((path.points[(k + 1) % path.points.size()] - path.points[k]).norm(), kProposedOutlineSpacingMm + 0.5);
  }
  // The plate from the proposed outline: its border on it, its overlap between the 6 and 8 mm asked.
  ImplantDesignOptions options;
  options.defectCentre = kDefectCentre;
  const ImplantDesign shown = designImplant(*defectiveEgg(), options);
  PlateOptions fromOutline;
  fromOutline.outline = path.points;
  const CranioplastyPlate made = makePlate(*defectiveEgg(), shown.solid.outerSurface, fromOutline);
  EXPECT_GT(made.overlapMinMm, 5.0);
  EXPECT_LT(made.overlapMaxMm, 9.0);
  ASSERT_TRUE(session.history().undo());
  EXPECT_FALSE(session.history().plan().findEntity(*id));
  EXPECT_TRUE(std::get<PlateProduct>(session.history().plan().products.front()).outline.empty());
  fs::remove_all(folder);
}

}  // namespace
}  // namespace calvaria::interaction

// The plate preview in an editing session: the plan's plate over the design shown is made in the
// background and drawn see-through; a change of its parameters (as the panel's sliders and the
// headset's buttons make it) gives a new plate that follows them; its proposed screw holes, taken
// into the plan, are drilled where they were; a refused plate is hidden and says why, and an undo
// brings the plate back. Tolerances in mm.
namespace calvaria::interaction {
namespace {

TEST(PlateParameters, StepsStayInTheirRangeAndHolesTurnOnAndOff) {
  PlateProduct plate;
  EXPECT_DOUBLE_EQ(*steppedPlateParameter(plate, PlateParameter::Thickness, 1), kPlateThicknessMm + 0.1);
  EXPECT_DOUBLE_EQ(*steppedPlateParameter(plate, PlateParameter::Overlap, -100), plateParameterRange(PlateParameter::Overlap).lowest);
  EXPECT_DOUBLE_EQ(*steppedPlateParameter(plate, PlateParameter::ScrewSpacing, 1), plateParameterRange(PlateParameter::ScrewSpacing).whenTurnedOn);
  EXPECT_FALSE(steppedPlateParameter(plate, PlateParameter::ScrewSpacing, -1));
  plate.screwSpacingMm = plateParameterRange(PlateParameter::ScrewSpacing).lowest;
  EXPECT_FALSE(steppedPlateParameter(plate, PlateParameter::ScrewSpacing, -1));  // below the lowest: off
  setPlateParameter(plate, PlateParameter::Thickness, 9.0);
  EXPECT_DOUBLE_EQ(plate.thicknessMm, plateParameterRange(PlateParameter::Thickness).highest);
  setPlateParameter(plate, PlateParameter::Overlap, std::nullopt);  // the overlap cannot be off
  EXPECT_DOUBLE_EQ(plate.overlapMm, kPlateOverlapMm);
  EXPECT_EQ(plateParameterNamed("perforation_spacing"), PlateParameter::PerforationSpacing);
  EXPECT_FALSE(plateParameterNamed("overlap_mm"));
  plate.outline = "cut-path-2";
  EXPECT_FALSE(plateParameterApplies(plate, PlateParameter::Overlap));
  EXPECT_TRUE(plateParameterApplies(plate, PlateParameter::Thickness));
}

TEST(PlatePreview, AnEditingSessionShowsThePlateAndFollowsItsParameters) {
  const fs::path folder = fs::temp_directory_path() / "calvaria_plate_preview_test";
  Plan plan = eggDesignPlan(folder, "plate-preview");
  PlateProduct product;
  product.id = "plate";
  product.design = "implant-design-1";
  product.file = "plate.stl";
  product.overlapMm = 8.0;
  product.screwDiameterMm = 3.0;
  plan.products.push_back(product);
  savePlan(plan, folder / "plate.plan.json");
  EditingSession session(folder / "plate.plan.json", loadPlan(folder / "plate.plan.json"));
  const auto plateMesh = [&]() -> const render::SceneMesh* {
    for (const render::SceneMesh& mesh : session.scene().meshes)
      if (mesh.name == "plate (preview)") return &mesh;
    return nullptr;
  };
  session.waitForPlate();
  ASSERT_TRUE(session.shownPlate()) << session.plateStatus();
  EXPECT_NE(session.plateStatus().find("plate made in"), std::string::npos) << session.plateStatus();
  const CranioplastyPlate& first = *session.shownPlate();
  EXPECT_GT(first.overlapMinMm, 7.0);
  EXPECT_LT(first.overlapMaxMm, 9.0);
  EXPECT_TRUE(first.screwHoles.empty());
  ASSERT_TRUE(plateMesh());
  EXPECT_TRUE(plateMesh()->visible);
  EXPECT_FLOAT_EQ(plateMesh()->opacity, kPlateOpacity);

  // Wider, thicker, with screw holes: one step, and the plate made again follows it.
  session.history().apply("plate parameters", [](Plan& edited) {
    PlateProduct& plate = *plateNamed(edited, "plate");
    setPlateParameter(plate, PlateParameter::Overlap, 12.0);
    setPlateParameter(plate, PlateParameter::Thickness, 0.8);
    setPlateParameter(plate, PlateParameter::ScrewSpacing, 12.0);
  });
  session.waitForPlate();
  ASSERT_TRUE(session.shownPlate()) << session.plateStatus();
  const CranioplastyPlate& wider = *session.shownPlate();
  EXPECT_GT(wider.overlapMinMm, 11.0);
  EXPECT_LT(wider.overlapMaxMm, 13.0);
  EXPECT_NEAR(wider.thicknessMean, 0.8, 0.05);
  EXPECT_GE(wider.screwHoles.size(), 8u);
  EXPECT_NE(session.plateStatus().find(std::to_string(wider.screwHoles.size()) + " screw holes"), std::string::npos) << session.plateStatus();

  // The proposed holes taken into the plan, to be moved one by one: the same holes, drawn as balls.
  const std::size_t proposed = wider.screwHoles.size();
  ASSERT_TRUE(session.takeProposedScrews()) << session.plateProblem();
  const auto& taken = std::get<PlateProduct>(session.history().plan().products.front());
  EXPECT_FALSE(taken.screwSpacingMm);
  EXPECT_EQ(taken.screwPositions.size(), proposed);
  session.waitForPlate();
  ASSERT_TRUE(session.shownPlate()) << session.plateStatus();
  EXPECT_EQ(session.shownPlate()->screwHoles.size(), proposed);
  std::size_t balls = 0;
  for (const auto& marker : session.scene().markers) balls += marker.colour == kScrewColour;
  EXPECT_EQ(balls, proposed);

  // A 3 mm screw hole does not fit a 3 mm overlap: refused, said, and the plate hidden.
  session.history().apply("narrow", [](Plan& edited) { setPlateParameter(*plateNamed(edited, "plate"), PlateParameter::Overlap, 3.0); });
  session.waitForPlate();
  EXPECT_FALSE(session.shownPlate());
  EXPECT_NE(session.plateStatus().find("plate not made: plate: a screw hole"), std::string::npos) << session.plateStatus();
  ASSERT_TRUE(plateMesh());
  EXPECT_FALSE(plateMesh()->visible);
  ASSERT_TRUE(session.history().undo());
  session.waitForPlate();
  ASSERT_TRUE(session.shownPlate()) << session.plateStatus();
  EXPECT_GT(session.shownPlate()->overlapMinMm, 11.0);
  EXPECT_TRUE(plateMesh()->visible);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace calvaria::interaction
