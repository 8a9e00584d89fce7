// calvaria run: determinism, input verification before any output, and the report's figures.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/file_io.hpp"
#include "calvaria/planning/plan_run.hpp"
#include "calvaria/planning/sha256.hpp"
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

}  // namespace
}  // namespace calvaria
