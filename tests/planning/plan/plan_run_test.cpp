// calvaria run: determinism, input verification before any output, and the report's figures.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/sha256.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_run.hpp"
#include "test_folder.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

class PlanRun : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::freshTestFolder("calvaria_run");
    fs::create_directories(folder_ / "inputs");
    fs::copy_file(fs::path(CALVARIA_TEST_DATA) / "good" / "cube_ascii.stl", folder_ / "inputs" / "cube.stl");
    fs::copy_file(fs::path(CALVARIA_TEST_DATA) / "good" / "mask_gzip.nrrd", folder_ / "inputs" / "mask.nrrd");
    plan_.id = "test-plan";
    plan_.date = "2026-12-13";
    plan_.inputs = {{"cube", InputKind::Mesh, "inputs/cube.stl", sha256OfFile(folder_ / "inputs" / "cube.stl")},
                    {"mask", InputKind::Volume, "inputs/mask.nrrd", sha256OfFile(folder_ / "inputs" / "mask.nrrd")}};
    plan_.products = {CleanMeshProduct{"cube-clean", "cube", "cube.ply"},
                      MeshFromVolumeProduct{"mask-surface", "mask", "mask.stl", 11.5, 0.0, false, 0.0, 0}};
    planFile_ = folder_ / "plan.json";
    savePlan(plan_, planFile_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path folder_, planFile_;
  Plan plan_;
};

TEST_F(PlanRun, SamePlanGivesByteIdenticalProducts) {
  const RunResult first = runPlan(plan_, planFile_, folder_ / "a");
  const RunResult second = runPlan(plan_, planFile_, folder_ / "b");
  ASSERT_EQ(first.files.size(), 3u);
  for (std::size_t i = 0; i < first.files.size(); ++i)
    EXPECT_EQ(readFileBytes(first.files[i]), readFileBytes(second.files[i])) << first.files[i];
}

TEST_F(PlanRun, ReportHoldsParametersAndFigures) {
  const RunResult result = runPlan(plan_, planFile_, folder_ / "out");
  const auto report = nlohmann::json::parse(readFileBytes(result.report));
  EXPECT_EQ(report["plan"]["id"], "test-plan");
  EXPECT_EQ(report["inputs"][0]["status"], "verified");
  const auto& cube = report["products"][0];
  EXPECT_EQ(cube["statistics"]["triangles"], 12);
  EXPECT_EQ(cube["statistics"]["watertight"], true);
  EXPECT_NEAR(cube["statistics"]["volume_mm3"].get<double>(), 1000.0, 1e-9);
  const auto& surface = report["products"][1];
  EXPECT_EQ(surface["parameters"]["iso"], 11.5);
  EXPECT_EQ(surface["statistics"]["watertight"], true);
}

TEST_F(PlanRun, ChangedInputStopsTheRunBeforeAnythingIsWritten) {
  writeFileAtomically(folder_ / "inputs" / "cube.stl", readFileBytes(fs::path(CALVARIA_TEST_DATA) / "good" / "cube_le.ply"));
  try {
    runPlan(plan_, planFile_, folder_ / "out");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("input 'cube'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("changed since the plan recorded it"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(folder_ / "out"));
}

TEST_F(PlanRun, AcceptedChangeIsRunAndReported) {
  std::string text = readFileBytes(folder_ / "inputs" / "cube.stl");
  text.replace(text.find("solid cube"), 10, "solid CUBE");  // same geometry, other bytes
  writeFileAtomically(folder_ / "inputs" / "cube.stl", text);
  std::vector<std::string> warnings;
  RunOptions options;
  options.acceptChangedInputs = true;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  const RunResult result = runPlan(plan_, planFile_, folder_ / "out", options);
  EXPECT_EQ(warnings.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(readFileBytes(result.report))["inputs"][0]["status"], "changed");
}

// An osteotomy along a cut path of the plan: the closed path of tests/data/flap_path.json on the CT
// skull lifts out a flap (10.6 cm³ of the skull's 418 cm³); the report lists the path, and the
// segments, the kerf and the skull's volume agree within 0.1 %.
// The outer table from the bundled mask's slices (quads kept) and from a skull mesh resliced.
TEST_F(PlanRun, MakesTheOuterSurfaceOfAVolumeAndOfAMesh) {
  fs::copy_file(fs::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd", folder_ / "inputs" / "Skull.nrrd");
  fs::copy_file(fs::path(CALVARIA_TEST_DATA) / "ct_skull_40k.stl", folder_ / "inputs" / "skull.stl");
  plan_.inputs = {{"ct", InputKind::Volume, "inputs/Skull.nrrd", sha256OfFile(folder_ / "inputs" / "Skull.nrrd")},
                  {"skull", InputKind::Mesh, "inputs/skull.stl", sha256OfFile(folder_ / "inputs" / "skull.stl")}};
  OuterSurfaceProduct fromVolume, fromMesh;
  fromVolume.id = "outer", fromVolume.input = "ct", fromVolume.file = "outer.obj";
  fromMesh.id = "outer-mesh", fromMesh.input = "skull", fromMesh.file = "outer_mesh.stl";
  plan_.products = {fromVolume, fromMesh};
  savePlan(plan_, planFile_);
  const RunResult result = runPlan(loadPlan(planFile_), planFile_, folder_ / "out");
  const auto report = nlohmann::json::parse(readFileBytes(result.report))["products"];
  EXPECT_EQ(report[0]["type"], "outer_surface");
  EXPECT_EQ(report[0]["threshold"], 0.5);  // a mask's
  EXPECT_GT(report[0]["slices_used"]["count"].get<int>(), 90);
  EXPECT_EQ(report[0]["splines"]["missing_accuracy"], 0);
  EXPECT_LE(report[0]["splines"]["obtained_accuracy_mm"]["mean"].get<double>(), 1.0);
  const int quads = report[0]["mesh"]["quads"].get<int>();
  EXPECT_EQ(quads, (report[0]["slices_used"]["count"].get<int>() - 1) * kPointsPerSpline);
  const std::string obj = readFileBytes(folder_ / "out" / "outer.obj");
  EXPECT_NE(obj.find(std::to_string(quads) + " quads"), std::string::npos);
  EXPECT_EQ(readMesh(folder_ / "out" / "outer.obj").F.rows(), report[0]["mesh"]["triangles"].get<int>());  // read as triangles
  EXPECT_FALSE(report[1].contains("threshold"));
  EXPECT_GT(report[1]["slices_used"]["count"].get<int>(), 60);
  EXPECT_EQ(readMesh(folder_ / "out" / "outer_mesh.stl").F.rows(), report[1]["mesh"]["triangles"].get<int>());
}

TEST_F(PlanRun, AnOsteotomyAlongAClosedCutPathLiftsOutABoneFlap) {
  fs::copy_file(fs::path(CALVARIA_TEST_DATA) / "ct_skull_40k.stl", folder_ / "inputs" / "skull.stl");
  plan_.inputs.push_back({"skull", InputKind::Mesh, "inputs/skull.stl", sha256OfFile(folder_ / "inputs" / "skull.stl")});
  const auto drawn = nlohmann::json::parse(readFileBytes(fs::path(CALVARIA_TEST_DATA) / "flap_path.json"));
  CutPathEntity flap;
  flap.id = "cut-path-1", flap.name = "Parietal flap", flap.closed = true;
  for (const auto& p : drawn["points"]) flap.points.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  plan_.entities = {flap};
  OsteotomyProduct cut;
  cut.id = "craniotomy", cut.input = "skull", cut.file = "skull.stl", cut.paths = {"cut-path-1"}, cut.kerfMm = 1.0;
  plan_.products = {cut};
  savePlan(plan_, planFile_);
  const RunResult result = runPlan(loadPlan(planFile_), planFile_, folder_ / "out");
  const auto report = nlohmann::json::parse(readFileBytes(result.report))["products"][0];
  EXPECT_EQ(report["paths"][0], "cut-path-1");
  const auto& segments = report["segments"];
  ASSERT_GE(segments.size(), 2u);
  double total = report["kerf_volume_mm3"].get<double>();
  for (const auto& segment : segments) {
    EXPECT_TRUE(segment["watertight"].get<bool>());
    total += segment["volume_mm3"].get<double>();
  }
  EXPECT_NEAR(segments[1]["volume_mm3"].get<double>(), 10585.0, 0.02 * 10585.0);  // the flap
  EXPECT_NEAR(total, report["input_volume_mm3"].get<double>(), 1e-3 * report["input_volume_mm3"].get<double>());
}

// An osteotomy of the cube in a plan: two cutting planes make four segments; the bone_segment entity
// whose seed lies in one of them names it and moves it 10 mm up and 90° about z; the plan reads back
// to the same bytes, and references to the wrong kind of entity are refused by field.
TEST_F(PlanRun, AnOsteotomyCutsTheBoneIntoSegmentsAndMovesTheNamedOne) {
  CuttingPlaneEntity across{"cutting-plane-1", "across", Plane{Eigen::Vector3d(5.0, 5.0, 5.0), Eigen::Vector3d::UnitX()}};
  CuttingPlaneEntity along{"cutting-plane-2", "along", Plane{Eigen::Vector3d(5.0, 3.0, 5.0), Eigen::Vector3d::UnitY()}};
  BoneSegmentEntity moved;
  moved.id = "bone-segment-3";
  moved.name = "left upper block";
  moved.osteotomy = "cut";
  moved.seed = Eigen::Vector3d(8.0, 8.0, 5.0);  // in the piece x > 5, y > 3 (10 x 7 x 5 mm less the kerf)
  moved.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(EIGEN_PI / 2.0, Eigen::Vector3d::UnitZ()));
  moved.translation = Eigen::Vector3d(0.0, 0.0, 10.0);
  plan_.entities = {across, along, moved};
  OsteotomyProduct cut;
  cut.id = "cut", cut.input = "cube", cut.file = "block.stl", cut.planes = {"cutting-plane-1", "cutting-plane-2"}, cut.kerfMm = 1.0;
  plan_.products = {cut};
  savePlan(plan_, planFile_);
  EXPECT_EQ(formatPlan(loadPlan(planFile_)), readFileBytes(planFile_));

  const RunResult result = runPlan(loadPlan(planFile_), planFile_, folder_ / "out");
  const auto report = nlohmann::json::parse(readFileBytes(result.report));
  const auto& segments = report["products"][0]["segments"];
  ASSERT_EQ(segments.size(), 4u);
  // Pieces of 4.5 x 6.5, 4.5 x 6.5, 4.5 x 2.5, 4.5 x 2.5 mm over 10 mm height, largest first.
  EXPECT_NEAR(segments[0]["volume_mm3"].get<double>(), 292.5, 0.01);
  EXPECT_NEAR(segments[3]["volume_mm3"].get<double>(), 112.5, 0.01);
  EXPECT_NEAR(report["products"][0]["kerf_volume_mm3"].get<double>(), 1000.0 - 2 * 292.5 - 2 * 112.5, 0.01);
  int named = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    EXPECT_TRUE(segments[k]["watertight"].get<bool>());
    const TriMesh mesh = readMesh(folder_ / "out" / segments[k]["file"].get<std::string>());
    if (!segments[k].contains("segment")) continue;
    ++named;
    EXPECT_EQ(segments[k]["segment"], "bone-segment-3");
    EXPECT_NEAR(segments[k]["moved"]["rotation_deg"].get<double>(), 90.0, 1e-9);
    // The block x in [5.5, 10], y in [3.5, 10], z in [0, 10], turned 90° about z and lifted 10 mm.
    const BoundingBox box = boundingBox(mesh);
    EXPECT_NEAR((box.min - Eigen::Vector3d(-10.0, 5.5, 10.0)).norm(), 0.0, 1e-5);
    EXPECT_NEAR((box.max - Eigen::Vector3d(-3.5, 10.0, 20.0)).norm(), 0.0, 1e-5);
  }
  EXPECT_EQ(named, 1);
  EXPECT_EQ(result.files.size(), 5u);  // four segments and the report
}

TEST_F(PlanRun, ABoneSegmentWhoseSeedLiesInNoSegmentStopsTheRunByName) {
  CuttingPlaneEntity across{"cutting-plane-1", "", Plane{Eigen::Vector3d(5.0, 5.0, 5.0), Eigen::Vector3d::UnitX()}};
  BoneSegmentEntity lost;
  lost.id = "bone-segment-2", lost.osteotomy = "cut", lost.seed = Eigen::Vector3d(5.0, 5.0, 5.0);  // in the kerf
  plan_.entities = {across, lost};
  OsteotomyProduct cut;
  cut.id = "cut", cut.input = "cube", cut.file = "block.stl", cut.planes = {"cutting-plane-1"};
  plan_.products = {cut};
  try {
    runPlan(plan_, planFile_, folder_ / "out");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bone segment 'bone-segment-2'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lies in no segment"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace calvaria
