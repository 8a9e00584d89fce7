// The bundled template plan (assets/plans/templates.plan.json) run as `calvaria run` runs it: the
// frontal and the occipital bone each get a strip template whose flat lines keep their curves'
// lengths (within 0.05 mm), whose mesh lies on the bone where the cut left the segment (every vertex
// within 0.05 mm, checked against the written segment moved back), and whose PDF is the same bytes
// when the plan runs again. A template point off its segment stops the run by name, with no PDF.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_run.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "test_folder.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;
const fs::path kTemplatePlan = fs::path(CALVARIA_ASSETS) / "plans" / "templates.plan.json";

StripTemplateEntity& entityNamed(Plan& plan, const std::string& id) {
  for (Entity& entity : plan.entities)
    if (auto* strips = std::get_if<StripTemplateEntity>(&entity); strips && strips->id == id) return *strips;
  throw std::runtime_error("no template " + id);
}

class TemplatePlan : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = testing::freshTestFolder("calvaria_templates"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(folder_);
  }
  fs::path folder_;
};

TEST_F(TemplatePlan, EachMovedSegmentGetsATemplateOnItsBone) {
  const Plan plan = loadPlan(kTemplatePlan);
  const RunResult result = runPlan(plan, kTemplatePlan, folder_ / "a");
  const auto report = nlohmann::json::parse(readFileBytes(result.report));
  const auto& products = report["products"];
  ASSERT_EQ(products.size(), 3u);
  const auto& segments = products[0]["segments"];
  for (std::size_t k : {1u, 2u}) {
    const auto& made = products[k];
    SCOPED_TRACE(made["id"].get<std::string>());
    EXPECT_EQ(made["type"], "strip_template");
    EXPECT_EQ(made["strip_count"], 4);  // the main strip and three vertical ones
    EXPECT_LE(made["max_flat_length_error_mm"].get<double>(), 0.05);
    for (const auto& strip : made["strips"])
      for (const auto& line : strip["lines"])
        EXPECT_NEAR(line["flat_length_mm"].get<double>(), line["curve_length_mm"].get<double>(), 0.05);
    EXPECT_EQ(made["sheets"], 1);
    EXPECT_EQ(made["positioning"].size(), 16u);  // 8 strip ends to 2 reference points

    // The template mesh against the segment as written (moved), moved back where the cut left it.
    const std::string segmentId = made["segment"];
    const auto* segment = std::get_if<BoneSegmentEntity>(plan.findEntity(segmentId));
    ASSERT_NE(segment, nullptr);
    TriMesh bone;
    for (const auto& written : segments)
      if (written.value("segment", "") == segmentId) bone = readMesh(folder_ / "a" / written["file"].get<std::string>());
    ASSERT_FALSE(bone.empty());
    const Eigen::Isometry3d back = segment->pose().inverse();
    transformMesh(bone, back.linear(), back.translation());
    const TriMesh strips = readMesh(folder_ / "a" / made["stl"].get<std::string>());
    EXPECT_EQ(meshStatistics(strips).components, 1);
    const SurfaceIndex index(bone);
    double farthest = 0.0;
    for (Eigen::Index v = 0; v < strips.V.rows(); ++v) farthest = std::max(farthest, index.closestPoint(strips.V.row(v).transpose())->distance);
    EXPECT_LT(farthest, 0.05);
    EXPECT_LE(made["template_mesh"]["max_distance_to_bone_mm"].get<double>(), 0.05);
    EXPECT_TRUE(fs::exists(folder_ / "a" / made["svg"].get<std::string>()));
  }
  // Again: the same printout, byte for byte.
  runPlan(plan, kTemplatePlan, folder_ / "b");
  for (const char* file : {"template_frontal_bone.pdf", "template_frontal_bone.svg", "template_occipital_bone.stl"})
    EXPECT_EQ(readFileBytes(folder_ / "a" / file), readFileBytes(folder_ / "b" / file)) << file;
}

// The frontal template laid on the outer table from contours (the skull resliced) instead of on the
// segment's own faces: the same strips within 2.5 mm of length (measured: 0.0-2.0 mm), within a
// millimetre of the bone, over the same area.
TEST_F(TemplatePlan, ATemplateCanLieOnTheOuterSurfaceFromContours) {
  Plan plan = loadPlan(kTemplatePlan);
  OuterSurfaceProduct outer;
  outer.id = "outer", outer.input = "skull-mesh", outer.file = "outer.obj", outer.pointsPerSpline = 300;
  outer.lowestMm = 110.0;  // the frontal segment reaches below the vault, to the cut above the brow
  plan.products.insert(plan.products.begin(), outer);
  entityNamed(plan, "strip-template-9").outerSurface = "outer";
  const RunResult result = runPlan(plan, kTemplatePlan, folder_ / "contours");
  const RunResult plain = runPlan(loadPlan(kTemplatePlan), kTemplatePlan, folder_ / "plain");
  const auto onContours = nlohmann::json::parse(readFileBytes(result.report))["products"][2];
  const auto onSegment = nlohmann::json::parse(readFileBytes(plain.report))["products"][1];
  ASSERT_EQ(onContours["id"], onSegment["id"]);
  EXPECT_EQ(onContours["strip_count"], onSegment["strip_count"]);
  EXPECT_NEAR(onContours["outer_surface"]["area_mm2"].get<double>(), onSegment["outer_surface"]["area_mm2"].get<double>(),
              0.05 * onSegment["outer_surface"]["area_mm2"].get<double>());  // measured 12,929 against 13,255 mm²
  for (std::size_t k = 0; k < onSegment["strips"].size(); ++k)
    for (std::size_t line = 0; line < 3; ++line)
      EXPECT_NEAR(onContours["strips"][k]["lines"][line]["curve_length_mm"].get<double>(),
                  onSegment["strips"][k]["lines"][line]["curve_length_mm"].get<double>(), 2.5);
  // Against the skull itself: the template on the contours lies within a millimetre of the bone.
  const TriMesh skull = readMesh(fs::path(CALVARIA_ASSETS) / "meshes" / "skull.obj");
  const SurfaceIndex index(skull);
  const TriMesh strips = readMesh(folder_ / "contours" / onContours["stl"].get<std::string>());
  double farthest = 0.0;
  for (Eigen::Index v = 0; v < strips.V.rows(); ++v) farthest = std::max(farthest, index.closestPoint(strips.V.row(v).transpose())->distance);
  EXPECT_LT(farthest, 1.0);
  // A template naming no outer_surface product is refused by field.
  entityNamed(plan, "strip-template-9").outerSurface = "osteotomy";
  EXPECT_THROW(
      {
        try {
          parsePlan(formatPlan(plan), kTemplatePlan);
        } catch (const PlanError& e) {
          EXPECT_NE(std::string(e.what()).find("entity strip-template-9.outer_surface: names no outer_surface product"), std::string::npos) << e.what();
          throw;
        }
      },
      PlanError);
}

TEST_F(TemplatePlan, ATemplateIsPlacedFromTheNearestEndsOfATemplatePlacedBefore) {
  Plan plan = loadPlan(kTemplatePlan);
  entityNamed(plan, "strip-template-10").references = {"strip-template-9"};
  const RunResult result = runPlan(plan, kTemplatePlan, folder_ / "out");
  const auto report = nlohmann::json::parse(readFileBytes(result.report));
  const auto& positioning = report["products"][2]["positioning"];
  ASSERT_EQ(positioning.size(), 8u);  // each of the occipital template's 8 ends
  for (const auto& distance : positioning) {
    EXPECT_EQ(distance["reference"].get<std::string>().rfind("Frontal template ", 0), 0u) << distance;
    // The frontal bone's strips end at y ≤ −40.5 mm (its cut), the occipital bone's at y ≥ 40.5 mm.
    EXPECT_GT(distance["distance_mm"].get<double>(), 81.0) << distance;
  }
  // The nearest ends of the two: the tops of their middle vertical strips, either side of the vertex
  // (both patterns print with the top of the head up).
  EXPECT_EQ(positioning[5]["end"], "V2.2");
  EXPECT_EQ(positioning[5]["reference"], "Frontal template V2.2");
}

TEST_F(TemplatePlan, APointOffTheSegmentStopsTheRunByNameWithNoPrintout) {
  Plan plan = loadPlan(kTemplatePlan);
  entityNamed(plan, "strip-template-9").mainPoints[0].y() -= 10.0;  // 10 mm in front of the forehead
  try {
    runPlan(plan, kTemplatePlan, folder_ / "out");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("strip template 'strip-template-9' on segment 'bone-segment-4'"), std::string::npos) << message;
    EXPECT_NE(message.find("main point 1"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(folder_ / "out" / "template_frontal_bone.pdf"));
  EXPECT_FALSE(fs::exists(folder_ / "out" / "report.json"));
}

}  // namespace
}  // namespace calvaria
