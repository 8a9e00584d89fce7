// Implant designs in the plan: the entity and the defect/implant products read and write exactly,
// their references are checked, `calvaria run` designs the implant and measures it against the bone
// the defect removed, and recorded markers reproduce the design. Tolerances are in mm.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/plan/implant_plan.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_run.hpp"
#include "plan_error.hpp"
#include "synthetic_meshes.hpp"
#include "test_folder.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

const Eigen::Vector3d kDefectCentre(54.2, 10.0, 40.0);  // on the egg's outer surface, left side

Plan eggPlan() {
  Plan plan;
  plan.id = "implant-plan";
  plan.date = "2026-12-13";
  plan.inputs = {{"egg", InputKind::Mesh, "egg.stl", std::nullopt}};
  ImplantDesignEntity design;
  design.id = plan.newEntityId("implant-design");
  design.name = "Left parietal";
  design.skull = "egg-with-defect";
  design.defectCentre = kDefectCentre;
  plan.entities.push_back(design);
  DefectProduct defect;
  defect.id = "egg-with-defect";
  defect.input = "egg";
  defect.file = "egg_with_defect.stl";
  defect.pieceFile = "removed_bone.stl";
  defect.centre = kDefectCentre;
  defect.radius = 22.0;
  plan.products = {defect, ImplantProduct{"implant", design.id, "implant.stl", "egg-with-defect"}};
  return plan;
}

using testing::planErrorOf;

TEST(ImplantPlan, DesignAndProductsReadBackToTheSameBytes) {
  Plan plan = eggPlan();
  auto& design = std::get<ImplantDesignEntity>(plan.entities[0]);
  design.referenceMethod = ReferenceMethod::Sphere;
  design.plainSphere = true;
  design.symmetryPlane = Plane{Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::UnitX()};
  design.markerSpacingMm = 2.5;
  design.thicknessMm = 4.0;
  design.smoothingRadiusMm = 5.0;
  design.smoothingIterations = 0;
  design.markers = {{"marker-7", MarkerKind::Edge, MarkerSide::Inside, Eigen::Vector3d(1.25, -2, 3)}};
  auto& defect = std::get<DefectProduct>(plan.products[0]);
  defect.bevelDegrees = -25.0;
  defect.raggedMm = 1.5;
  defect.aspect = 2.2;
  defect.orientationDegrees = 30.0;
  defect.irregularity = 0.2;
  defect.seed = 7;
  const std::string text = formatPlan(plan);
  const Plan back = parsePlan(text, "plan.json");
  EXPECT_EQ(formatPlan(back), text);
  const auto& read = std::get<ImplantDesignEntity>(back.entities[0]);
  EXPECT_EQ(read.referenceMethod, ReferenceMethod::Sphere);
  EXPECT_TRUE(read.plainSphere);
  EXPECT_EQ(read.markerSpacingMm, 2.5);
  EXPECT_EQ(read.smoothingIterations, 0);
  EXPECT_FALSE(read.clearanceMm.has_value());  // not set: the core's default applies
  ASSERT_EQ(read.markers.size(), 1u);
  EXPECT_EQ(read.markers[0].kind, MarkerKind::Edge);
  EXPECT_EQ(read.markers[0].side, MarkerSide::Inside);
  EXPECT_EQ(read.markers[0].position, Eigen::Vector3d(1.25, -2, 3));
  EXPECT_EQ(std::get<ImplantProduct>(back.products[1]).compareWith, "egg-with-defect");
  const auto& readDefect = std::get<DefectProduct>(back.products[0]);
  EXPECT_EQ(readDefect.bevelDegrees, -25.0);
  EXPECT_EQ(readDefect.raggedMm, 1.5);
  EXPECT_EQ(readDefect.aspect, 2.2);
  EXPECT_EQ(readDefect.orientationDegrees, 30.0);
  EXPECT_EQ(readDefect.irregularity, 0.2);
  EXPECT_EQ(readDefect.seed, 7u);

  const ImplantDesignOptions options = implantDesignOptions(read, back, "plan.json");
  EXPECT_EQ(options.referenceMethod, ReferenceMethod::Sphere);
  EXPECT_FALSE(options.bendSphereToRing);
  EXPECT_EQ(options.proposal.spacing, 2.5);
  EXPECT_EQ(options.proposal.clearance, MarkerProposalOptions{}.clearance);
  EXPECT_EQ(options.solid.thickness, 4.0);
  EXPECT_EQ(options.smoothing.radius, 5.0);
  EXPECT_EQ(options.smoothing.borderWeight, MarkerSmoothingOptions{}.borderWeight);
  ASSERT_TRUE(options.markers.has_value());
  EXPECT_EQ(options.markers->size(), 1u);
}

TEST(ImplantPlan, ReferencesAndValuesAreChecked) {
  const std::string head = R"({"calvaria_plan": 1, "id": "p", "date": "2026-12-13",
    "inputs": [{"id": "m", "kind": "mesh", "path": "m.stl"}, {"id": "v", "kind": "volume", "path": "v.nrrd"}],)";
  const std::string design = R"({"type": "implant_design", "id": "d", "skull": "cut"})";
  const std::string defect = R"({"type": "defect", "id": "cut", "input": "m", "center": [0, 0, 0], "radius_mm": 20})";
  const std::string implant = R"({"type": "implant", "id": "i", "design": "d"})";
  auto plan = [&](const std::string& entities, const std::string& products) {
    return head + R"("entities": [)" + entities + R"(], "products": [)" + products + "]}";
  };
  EXPECT_EQ(planErrorOf(plan(design, defect + "," + implant)), "no error");
  EXPECT_NE(planErrorOf(plan("", defect + "," + implant)).find("products[1].design: names no implant_design entity"), std::string::npos);
  EXPECT_NE(planErrorOf(plan(design, implant + "," + defect)).find("not a mesh made before this product"), std::string::npos);
  EXPECT_NE(planErrorOf(plan(design, R"({"type": "defect", "id": "cut", "input": "v", "center": [0, 0, 0], "radius_mm": 20})"))
                .find("\"v\" is a volume"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(design, R"({"type": "defect", "id": "cut", "input": "m", "center": [0, 0, 0], "radius_mm": -1})"))
                .find("products[0].radius_mm: must be positive"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(design, R"({"type": "defect", "id": "cut", "input": "m", "center": [0, 0, 0], "radius_mm": 20, "seed": -3})"))
                .find("products[0].seed: must be a whole number from 0 to 4294967295"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(design, R"({"type": "defect", "id": "cut", "input": "m", "center": [0, 0, 0], "radius_mm": 20, "bevel_deg": "x"})"))
                .find("products[0].bevel_deg: expected a number"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(R"({"type": "implant_design", "id": "d", "skull": "cut", "template": "ellipse"})", defect))
                .find("entities[0].template: expected \"auto\""),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(R"({"type": "implant_design", "id": "d", "skull": "cut", "template": "mirror", "plain_sphere": true})", defect))
                .find("entities[0].plain_sphere: is only read with \"template\": \"sphere\" or \"auto\""),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(R"({"type": "implant_design", "id": "d", "skull": "cut", "plain_sphere": 1})", defect))
                .find("entities[0].plain_sphere: expected true or false"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(R"({"type": "implant_design", "id": "d", "skull": "cut", "smoothing": {"radius_mm": 0}})", defect))
                .find("entities[0].smoothing.radius_mm: must be positive"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(R"({"type": "implant_design", "id": "d", "skull": "cut", "markers": [{"id": "k", "kind": "edge",
                "side": "outside", "position": [0, 0]}]})",
                         defect))
                .find("entities[0].markers[0].position: expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(design, defect + R"(, {"type": "implant", "id": "i", "design": "d", "compare_with": "m"})"))
                .find("compare_with: names no defect product"),
            std::string::npos);
  EXPECT_NE(planErrorOf(plan(design, R"({"type": "defect", "id": "cut", "input": "m", "center": [0, 0, 0], "radius_mm": 20,
                "piece_file": "cut.stl"})"))
                .find("products[0].piece_file: another product already writes \"cut.stl\""),
            std::string::npos);
}

class ImplantPlanRun : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::freshTestFolder("calvaria_implant_plan");
    writeMesh(folder_ / "egg.stl", testing::eggSkull());
    planFile_ = folder_ / "plan.json";
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path folder_, planFile_;
};

TEST_F(ImplantPlanRun, RunCutsTheDefectDesignsTheImplantAndMeasuresIt) {
  const Plan plan = eggPlan();
  savePlan(plan, planFile_);
  const RunResult result = runPlan(plan, planFile_, folder_ / "out");
  const auto report = nlohmann::json::parse(readFileBytes(result.report));
  const auto& defect = report["products"][0];
  EXPECT_EQ(defect["statistics"]["watertight"], true);
  EXPECT_EQ(defect["piece_statistics"]["watertight"], true);
  const auto& implant = report["products"][1];
  EXPECT_EQ(implant["design"], "implant-design-1");
  EXPECT_EQ(implant["template"]["method"], "mirror");  // one-sided, auto
  EXPECT_GT(implant["markers"]["outside_edge"].get<int>(), 30);
  // The mirrored implant against the removed bone: within 0.3 mm on average, Dice over 0.9.
  EXPECT_LT(implant["accuracy"]["outer_surface_deviation_mm"]["mean"].get<double>(), 0.3);
  EXPECT_LT(implant["accuracy"]["outer_surface_deviation_mm"]["hd95"].get<double>(), 0.8);
  EXPECT_GT(implant["accuracy"]["dice_voxel_0_5_mm"].get<double>(), 0.9);
  const TriMesh solid = readMesh(folder_ / "out" / "implant.stl");
  EXPECT_TRUE(isWatertight(solid));
  EXPECT_NEAR(meshStatistics(solid).volume, implant["volume_mm3"].get<double>(), 1.0);
  EXPECT_TRUE(fs::exists(folder_ / "out" / "removed_bone.stl"));
}

TEST_F(ImplantPlanRun, RecordedDesignReproducesTheImplant) {
  Plan plan = eggPlan();
  const DefectResult defect = makeDefect(testing::eggSkull(), DefectSpec{kDefectCentre, 22.0});
  auto& entity = std::get<ImplantDesignEntity>(plan.entities[0]);
  const ImplantDesign first = designImplant(defect.defective, implantDesignOptions(entity, plan, planFile_));
  const unsigned long long before = plan.nextEntityNumber;
  recordDesign(entity, first, plan);
  ASSERT_EQ(entity.markers.size(), first.markers.size());
  EXPECT_EQ(entity.markers.front().id, "marker-" + std::to_string(before));
  EXPECT_EQ(plan.nextEntityNumber, before + first.markers.size());

  // Saved and read back, the plan's markers give the same implant without a proposal.
  savePlan(plan, planFile_);
  const Plan reread = loadPlan(planFile_);
  const auto& stored = std::get<ImplantDesignEntity>(reread.entities[0]);
  const ImplantDesignOptions options = implantDesignOptions(stored, reread, planFile_);
  ASSERT_TRUE(options.markers.has_value());
  const ImplantDesign second = designImplant(defect.defective, options);
  ASSERT_EQ(second.solid.mesh.V.rows(), first.solid.mesh.V.rows());
  EXPECT_LT((second.solid.mesh.V - first.solid.mesh.V).cwiseAbs().maxCoeff(), 1e-9);

  // A marker moved off its surface is refused by its id.
  Plan moved = reread;
  auto& edited = std::get<ImplantDesignEntity>(moved.entities[0]);
  edited.markers[3].position += 10.0 * (edited.markers[3].position - kDefectCentre).normalized() + Eigen::Vector3d(0, 0, 25);
  try {
    designImplant(defect.defective, implantDesignOptions(edited, moved, planFile_));
    ADD_FAILURE() << "a marker 25 mm off the skull was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(edited.markers[3].id), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace calvaria
