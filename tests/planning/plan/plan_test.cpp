// The Plan document: validation with exact error locations, canonical saving, atomic replacement.
#include <gtest/gtest.h>

#include <fstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "plan_error.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;
const fs::path kDemoPlan = fs::path(CALVARIA_ASSETS) / "plans" / "demo.plan.json";

std::string minimalPlan(const std::string& extra = "", const std::string& products = "") {
  return R"({"calvaria_plan": 1, "id": "p", "date": "2026-12-13",
             "inputs": [{"id": "m", "kind": "mesh", "path": "m.stl"}, {"id": "v", "kind": "volume", "path": "v.nrrd"}],
             "products": [)" + products + "]" + extra + "}";
}

using testing::planErrorOf;

TEST(Plan, DemoPlanLoads) {
  const Plan plan = loadPlan(kDemoPlan);
  EXPECT_EQ(plan.id, "demo-skull");
  EXPECT_EQ(plan.inputs.size(), 3u);
  EXPECT_EQ(plan.products.size(), 7u);
  ASSERT_TRUE(plan.inputs[0].sha256.has_value());
  EXPECT_TRUE(std::holds_alternative<MeshFromVolumeProduct>(plan.products[2]));
  EXPECT_EQ(std::get<MeshFromVolumeProduct>(plan.products[2]).iso, 0.5);  // given in the plan
  // The craniectomy cut into the CT skull, and the implant designed for it.
  ASSERT_TRUE(std::holds_alternative<DefectProduct>(plan.products[3]));
  EXPECT_EQ(std::get<DefectProduct>(plan.products[3]).input, "skull-from-ct");
  ASSERT_TRUE(std::holds_alternative<ImplantProduct>(plan.products[4]));
  const Entity* design = plan.findEntity(std::get<ImplantProduct>(plan.products[4]).design);
  ASSERT_NE(design, nullptr);
  EXPECT_EQ(std::get<ImplantDesignEntity>(*design).skull, "skull-with-defect");
  // A plate over the same defect, and its die.
  ASSERT_TRUE(std::holds_alternative<PlateProduct>(plan.products[5]));
  EXPECT_EQ(std::get<PlateProduct>(plan.products[5]).design, "implant-design-1");
  ASSERT_TRUE(std::holds_alternative<DieProduct>(plan.products[6]));
  EXPECT_EQ(std::get<DieProduct>(plan.products[6]).plate, "plate");
}

TEST(Plan, ErrorsNameTheFieldAtFault) {
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "colour": 1)")), "plan.json: colour: unknown field (not part of plan format version 1)");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "mesh_from_volume", "id": "s", "input": "v", "iso": "high"})")),
            "plan.json: products[0].iso: expected a number, found a string");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "clean_mesh", "id": "c", "input": "v"})")),
            "plan.json: products[0].input: \"v\" is a volume, this needs a mesh");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "clean_mesh", "id": "m", "input": "m"})")),
            "plan.json: products[0].id: the id \"m\" is used twice");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "clean_mesh", "id": "c", "input": "m", "file": "../escape.stl"})")),
            "plan.json: products[0].file: must be a plain file name inside the output folder, not '../escape.stl'");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "drill_guide", "id": "c"})")),
            "plan.json: products[0].type: unknown product type \"drill_guide\"");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "reference_point", "id": "n", "name": "Nasion", "position": [1, 2]}])")),
            "plan.json: entities[0].position: expected a list of 3 numbers [x, y, z] in mm");
  // Osteotomies cut along cutting_plane entities only, and bone segments belong to an osteotomy.
  const std::string point = R"({"type": "reference_point", "id": "p", "name": "Nasion", "position": [1, 2, 3]})";
  EXPECT_EQ(planErrorOf(minimalPlan(", \"entities\": [" + point + "]", R"({"type": "osteotomy", "id": "o", "input": "m", "planes": ["p"]})")),
            "plan.json: products[0].planes[0]: names no cutting_plane entity of this plan: \"p\"");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "osteotomy", "id": "o", "input": "m", "planes": []})")),
            "plan.json: products[0].planes: an osteotomy must name at least one cutting_plane or cut_path entity (in planes or paths)");
  EXPECT_EQ(planErrorOf(minimalPlan(", \"entities\": [" + point + "]", R"({"type": "osteotomy", "id": "o", "input": "m", "paths": ["p"]})")),
            "plan.json: products[0].paths[0]: names no cut_path entity of this plan: \"p\"");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "cut_path", "id": "c", "points": [[0, 0, 0], [1, 0, 0]], "closed": true}])")),
            "plan.json: entities[0].points: a closed path must hold at least three points");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "cut_path", "id": "c", "points": [[0, 0, 0], [1, 0]]}])")),
            "plan.json: entities[0].points[1]: expected a list of 3 numbers [x, y, z] in mm");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "measurement", "id": "m1", "kind": "angle", "points": [[0, 0, 0], [1, 0, 0]]}])")),
            "plan.json: entities[0].points: an angle measurement holds 3 points");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "measurement", "id": "m1", "kind": "to_reference", "points": [[0, 0, 0]], "reference": "x"}])")),
            "plan.json: entities[0].reference: names no reference_point entity of this plan: \"x\"");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "measurement", "id": "m1", "kind": "volume", "points": []}])")),
            "plan.json: entities[0].kind: expected \"distance\", \"to_reference\" or \"angle\", found \"volume\"");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "cutting_plane", "id": "c", "point": [0, 0, 0], "normal": [0, 0, 0]}])")),
            "plan.json: entities[0].normal: must not be the zero vector");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "bone_segment", "id": "b", "osteotomy": "x", "seed": [0, 0, 0]}])")),
            "plan.json: entities[0].osteotomy: names no osteotomy product of this plan: \"x\"");
  EXPECT_EQ(planErrorOf(minimalPlan(R"(, "entities": [{"type": "bone_segment", "id": "b", "osteotomy": "x", "seed": [0, 0, 0], "rotation": [2, 0, 0, 0]}])")),
            "plan.json: entities[0].rotation: expected a unit quaternion [w, x, y, z] (its length must be 1)");
  // Strip templates: on a bone segment cut out before them, measured from reference points, printed as a PDF.
  const std::string plane = R"({"type": "cutting_plane", "id": "c", "point": [0, 0, 0], "normal": [1, 0, 0]})";
  const std::string segment = R"({"type": "bone_segment", "id": "b", "osteotomy": "o", "seed": [1, 0, 0]})";
  const auto templateEntity = [](const std::string& extra) {
    return R"({"type": "strip_template", "id": "t", "segment": "b", "main_points": [[0, 0, 0], [1, 0, 0]])" + extra + "}";
  };
  const std::string osteotomy = R"({"type": "osteotomy", "id": "o", "input": "m", "planes": ["c"]})";
  const std::string printout = R"({"type": "strip_template", "id": "s", "template": "t"})";
  const auto entities = [&](const std::string& strips) { return ", \"entities\": [" + plane + ", " + segment + ", " + point + ", " + strips + "]"; };
  EXPECT_EQ(planErrorOf(minimalPlan(entities(templateEntity("")), printout + ", " + osteotomy)),
            "plan.json: products[0].template: its segment \"b\" is cut out by osteotomy \"o\", which must be listed before this product");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(templateEntity(R"(, "references": ["c"])")), osteotomy + ", " + printout)),
            "plan.json: entity t.references[0]: names no reference_point or other strip_template entity of this plan: \"c\"");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(templateEntity(R"(, "references": ["t"])")), osteotomy + ", " + printout)),
            "plan.json: entity t.references[0]: names no reference_point or other strip_template entity of this plan: \"t\"");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(templateEntity(R"(, "strip_width_mm": 0)")), osteotomy + ", " + printout)),
            "plan.json: entities[3].strip_width_mm: must be positive");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(R"({"type": "strip_template", "id": "t", "segment": "b", "main_points": [[0, 0, 0]]})"), osteotomy + ", " + printout)),
            "plan.json: entities[3].main_points: must hold at least two points");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(templateEntity("")), osteotomy + R"(, {"type": "strip_template", "id": "s", "template": "t", "file": "t.svg"})")),
            "plan.json: products[1].file: the printed template is a PDF: its name ends in .pdf");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(templateEntity("")), osteotomy + R"(, {"type": "strip_template", "id": "s", "template": "t", "paper": "a3"})")),
            "plan.json: products[1].paper: expected \"a4\" or \"letter\", found \"a3\"");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(templateEntity("")), osteotomy + R"(, {"type": "strip_template", "id": "s", "template": "b"})")),
            "plan.json: products[1].template: names no strip_template entity of this plan: \"b\"");
  EXPECT_EQ(planErrorOf(minimalPlan(entities(R"({"type": "strip_template", "id": "t", "segment": "c", "main_points": [[0, 0, 0], [1, 0, 0]]})"), osteotomy + ", " + printout)),
            "plan.json: entity t.segment: names no bone_segment entity of this plan: \"c\"");
}

// Plates span an implant_design's defect; dies are pressed from a plate listed before them; their
// sizes are refused as the core refuses them. Both read back to the same bytes.
TEST(Plan, PlatesAndDiesAreCheckedAndReadBack) {
  const std::string design = R"(, "entities": [{"type": "implant_design", "id": "d", "skull": "m"}])";
  const std::string plate =
      R"({"type": "plate", "id": "pl", "design": "d", "overlap_mm": 12, "thickness_mm": 0.6, "smoothing_mm2": 2.5, "screw_spacing_mm": 10, "perforation_spacing_mm": 6, "perforation_diameter_mm": 2, "overlap_by_side_mm": {"inferior": 5, "anterior": 6}})";
  const std::string die = R"({"type": "die", "id": "di", "plate": "pl", "extension_mm": 12, "trench_width_mm": 7, "trench_depth_mm": 2.5, "blank_diameter_mm": 200})";
  const Plan plan = parsePlan(minimalPlan(design, plate + ", " + die), "plan.json");
  const auto& readPlate = std::get<PlateProduct>(plan.products[0]);
  EXPECT_EQ(readPlate.file, "pl.stl");
  EXPECT_EQ(readPlate.overlapMm, 12.0);
  EXPECT_EQ(readPlate.smoothing, 2.5);
  EXPECT_EQ(plateOptionsOf(readPlate).screwSpacingMm, 10.0);
  EXPECT_EQ(plateOptionsOf(readPlate).screwDiameterMm, kPlateScrewDiameterMm);
  EXPECT_EQ(plateOptionsOf(readPlate).perforationSpacingMm, 6.0);
  EXPECT_EQ(plateOptionsOf(readPlate).perforationDiameterMm, 2.0);
  ASSERT_EQ(readPlate.sideOverlaps.size(), 2u);  // in the patient's sides' order
  EXPECT_EQ(readPlate.sideOverlaps[0].side, PatientSide::Anterior);
  EXPECT_EQ(readPlate.sideOverlaps[1].mm, 5.0);
  const auto& readDie = std::get<DieProduct>(plan.products[1]);
  EXPECT_EQ(readDie.plate, "pl");
  EXPECT_EQ(readDie.trenchDepthMm, 2.5);
  EXPECT_EQ(readDie.collarHeightMm, kDieCollarHeightMm);
  EXPECT_EQ(formatPlan(parsePlan(formatPlan(plan), "saved.json")), formatPlan(plan));
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "x"})")),
            "plan.json: products[0].design: names no implant_design entity of this plan: \"x\"");
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "thickness_mm": 4})")),
            "plan.json: products[0].id: plate: a thickness of 4 mm is outside 0.1-3 mm");
  const std::string paths =
      R"(, "entities": [{"type": "implant_design", "id": "d", "skull": "m"}, {"type": "cut_path", "id": "open", "points": [[0, 0, 0], [1, 0, 0]]},
                        {"type": "cut_path", "id": "round", "points": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "closed": true}])";
  const Plan outlined = parsePlan(minimalPlan(paths, R"({"type": "plate", "id": "pl", "design": "d", "outline": "round"})"), "plan.json");
  EXPECT_EQ(std::get<PlateProduct>(outlined.products[0]).outline, "round");
  EXPECT_EQ(formatPlan(parsePlan(formatPlan(outlined), "saved.json")), formatPlan(outlined));
  EXPECT_EQ(planErrorOf(minimalPlan(paths, R"({"type": "plate", "id": "pl", "design": "d", "outline": "open"})")),
            "plan.json: products[0].outline: the cut_path \"open\" is open; a plate's outline is a closed curve round the defect");
  EXPECT_EQ(planErrorOf(minimalPlan(paths, R"({"type": "plate", "id": "pl", "design": "d", "outline": "d"})")),
            "plan.json: products[0].outline: names no cut_path entity of this plan: \"d\"");
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "overlap_by_side_mm": {"lower": 5}})")),
            "plan.json: products[0].overlap_by_side_mm.lower: expected left, right, anterior, posterior, superior or inferior");
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "overlap_by_side_mm": {"inferior": 0}})")),
            "plan.json: products[0].id: plate: the overlap toward inferior must be more than 0 mm");
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "screw_spacing_mm": 3})")),
            "plan.json: products[0].id: plate: screw holes must be at least 5 mm apart");
  // Screw holes picked one by one: read back as given, not with a spacing beside them.
  const Plan picked = parsePlan(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "screw_positions": [[1, 2, 3], [4, 5, 6.5]]})"), "plan.json");
  ASSERT_EQ(std::get<PlateProduct>(picked.products[0]).screwPositions.size(), 2u);
  EXPECT_EQ(plateOptionsOf(std::get<PlateProduct>(picked.products[0])).screwPositions[1], Eigen::Vector3d(4, 5, 6.5));
  EXPECT_EQ(formatPlan(parsePlan(formatPlan(picked), "saved.json")), formatPlan(picked));
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "screw_spacing_mm": 10, "screw_positions": [[1, 2, 3]]})")),
            "plan.json: products[0].id: plate: screw holes picked one by one and a screw spacing cannot be given together");
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "screw_positions": [[1, 2]]})")),
            "plan.json: products[0].screw_positions[0]: expected a list of 3 numbers [x, y, z] in mm");
  EXPECT_EQ(planErrorOf(minimalPlan(design, R"({"type": "plate", "id": "pl", "design": "d", "perforation_spacing_mm": 4, "perforation_diameter_mm": 3})")),
            "plan.json: products[0].id: plate: a perforation must be 0.3 mm or more across and at most half its spacing");
  EXPECT_EQ(planErrorOf(minimalPlan(design, die + ", " + plate)), "plan.json: products[0].plate: names no plate product listed before this one: \"pl\"");
  EXPECT_EQ(planErrorOf(minimalPlan(design, plate + R"(, {"type": "die", "id": "di", "plate": "pl", "trench_width_mm": 2, "trench_depth_mm": 3})")),
            "plan.json: products[1].id: die: a trench 3 mm deep must be at least 6 mm wide (deeper than half its width is an undercut)");
}

TEST(Plan, OuterSurfacesAreCheckedAndReadBack) {
  const Plan plan = parsePlan(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "v", "file": "outer.obj", "threshold": 0.5,
      "accuracy_mm": 0.6, "points_per_spline": 120, "lowest_mm": 440},
      {"type": "outer_surface", "id": "o2", "input": "m", "slice_spacing_mm": 0.5, "outer_points": 400,
       "loop_search_center": [10, 20, 30], "loop_search_radius_mm": 15})"), "plan.json");
  const auto& fromVolume = std::get<OuterSurfaceProduct>(plan.products[0]);
  EXPECT_EQ(fromVolume.threshold, 0.5);
  EXPECT_EQ(fromVolume.accuracyMm, 0.6);
  EXPECT_EQ(fromVolume.pointsPerSpline, 120);
  EXPECT_EQ(fromVolume.lowestMm, 440.0);
  EXPECT_FALSE(fromVolume.highestMm);
  const auto& fromMesh = std::get<OuterSurfaceProduct>(plan.products[1]);
  EXPECT_EQ(fromMesh.file, "o2.stl");
  EXPECT_EQ(fromMesh.sliceSpacingMm, 0.5);
  EXPECT_EQ(fromMesh.outerPoints, 400);
  EXPECT_EQ(fromMesh.accuracyMm, kSplineAccuracyMm);
  EXPECT_EQ(fromMesh.loopSearchCentre, Eigen::Vector3d(10, 20, 30));
  EXPECT_EQ(fromMesh.loopSearchRadiusMm, 15.0);
  EXPECT_FALSE(fromVolume.loopSearchCentre);
  EXPECT_EQ(productType(plan.products[1]), "outer_surface");
  EXPECT_EQ(formatPlan(parsePlan(formatPlan(plan), "saved.json")), formatPlan(plan));
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "m", "threshold": 300})")),
            "plan.json: products[0].threshold: is for a volume input; a mesh is resliced as it is");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "v", "slice_spacing_mm": 2})")),
            "plan.json: products[0].slice_spacing_mm: is for a mesh input; a volume is contoured slice by slice");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "v", "accuracy_mm": 0})")),
            "plan.json: products[0].accuracy_mm: must be positive");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "v", "loop_search_center": [1, 2, 3]})")),
            "plan.json: products[0].loop_search_center: needs loop_search_radius_mm beside it");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "v", "points_per_spline": 4})")),
            "plan.json: products[0].points_per_spline: must be from 8 to 2000");
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "v", "lowest_mm": 5, "highest_mm": 4})")),
            "plan.json: products[0].highest_mm: must not lie below lowest_mm");
  // Open below: no bone to cut.
  EXPECT_EQ(planErrorOf(minimalPlan("", R"({"type": "outer_surface", "id": "o", "input": "v"},
      {"type": "defect", "id": "d", "input": "o", "center": [0, 0, 0], "radius_mm": 10})")),
            "plan.json: products[1].input: \"o\" is not a mesh made before this product (list it earlier)");
}

TEST(Plan, NewerVersionIsRefusedWithAClearMessage) {
  std::string json = minimalPlan();
  json.replace(json.find("\"calvaria_plan\": 1"), 18, "\"calvaria_plan\": 7");
  EXPECT_EQ(planErrorOf(json),
            "plan.json: calvaria_plan: this plan has format version 7, newer than the version 1 this Calvaria reads; "
            "update Calvaria to open it");
}

TEST(Plan, SavedPlanReadsBackToTheSameBytes) {
  Plan plan = loadPlan(kDemoPlan);
  plan.entities.push_back(ReferencePoint{plan.newEntityId("reference-point"), "Nasion", Eigen::Vector3d(0.5, -90.25, 120)});
  plan.entities.push_back(CutPathEntity{plan.newEntityId("cut-path"), "Flap", {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6.5), Eigen::Vector3d(7, 8, 9)}, true});
  const std::string text = formatPlan(plan);
  const Plan back = parsePlan(text, "saved.json");
  EXPECT_EQ(formatPlan(back), text);
  EXPECT_EQ(std::get<ReferencePoint>(back.entities[back.entities.size() - 2]).position, Eigen::Vector3d(0.5, -90.25, 120));
  const auto& path = std::get<CutPathEntity>(back.entities.back());
  EXPECT_TRUE(path.closed);
  ASSERT_EQ(path.points.size(), 3u);
  EXPECT_EQ(path.points[1], Eigen::Vector3d(4, 5, 6.5));
}

TEST(Plan, EntityIdsAreNeverReused) {
  Plan plan = parsePlan(minimalPlan(), "plan.json");
  const std::string first = plan.newEntityId("marker");
  plan.entities.push_back(ReferencePoint{first, "a", Eigen::Vector3d::Zero()});
  plan.entities.clear();  // deleted
  const Plan reloaded = parsePlan(formatPlan(plan), "plan.json");
  Plan copy = reloaded;
  EXPECT_NE(copy.newEntityId("marker"), first);
}

TEST(Plan, SaveIsAtomic) {
  const fs::path folder = fs::temp_directory_path() / ("calvaria_plan_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path file = folder / "plan.json";
  Plan plan = loadPlan(kDemoPlan);
  savePlan(plan, file);
  const std::string before = readFileBytes(file);

  // A save that cannot complete (its target is now a folder) leaves neither a changed plan nor a
  // temporary file behind.
  const fs::path blocked = folder / "blocked.json";
  fs::create_directories(blocked);
  EXPECT_THROW(savePlan(plan, blocked), FileError);
  EXPECT_EQ(readFileBytes(file), before);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 2u);  // plan.json and the blocking folder, no leftovers
  fs::remove_all(folder);
}

}  // namespace
}  // namespace calvaria
