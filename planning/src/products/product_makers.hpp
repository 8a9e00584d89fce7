#pragma once
// Internal: one function per product type. Each reads its input, writes its file into the output
// folder and returns its entry for report.json. Later product types add a maker here.

#include <nlohmann/json.hpp>

#include "calvaria/planning/mesh_topology.hpp"
#include "calvaria/planning/plan.hpp"
#include "calvaria/planning/plan_run.hpp"

namespace calvaria::detail {

using ReportJson = nlohmann::ordered_json;

struct ProductContext {
  const Plan& plan;
  std::filesystem::path planFile;
  std::filesystem::path outputFolder;
  std::function<void(double)> progress;
};

ReportJson makeCleanMesh(const CleanMeshProduct& product, const ProductContext& context);
ReportJson makeMeshFromVolume(const MeshFromVolumeProduct& product, const ProductContext& context);

// The figures of a mesh as they appear in every report.
ReportJson statisticsJson(const MeshStatistics& stats);

}  // namespace calvaria::detail
