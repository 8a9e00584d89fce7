#pragma once
// Internal: one function per product type. Each reads its input, writes its file into the output
// folder and returns its entry for report.json. Later product types add a maker here.

#include <nlohmann/json.hpp>

#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/plan/plan.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"
#include "calvaria/planning/plan/plan_run.hpp"

namespace calvaria::detail {

using ReportJson = nlohmann::ordered_json;

struct ProductContext {
  const Plan& plan;
  std::filesystem::path planFile;
  std::filesystem::path outputFolder;
  std::function<void(double)> progress;
  // The plan's evaluation for this run: the mesh inputs read so far, what earlier products made,
  // the osteotomies, templates and implants as the plan makes them.
  PlanEvaluation& evaluation;
};

// The mesh an earlier product of the run made, or a mesh input (read once).
const TriMesh& sourceMesh(const std::string& id, const ProductContext& context);

// Each maker returns the product's report entry and, for products that make a mesh, hands it to
// the evaluation for the products after it.
ReportJson makeCleanMesh(const CleanMeshProduct& product, const ProductContext& context);
ReportJson makeMeshFromVolume(const MeshFromVolumeProduct& product, const ProductContext& context);
ReportJson makeDefect(const DefectProduct& product, const ProductContext& context);
ReportJson makeImplant(const ImplantProduct& product, const ProductContext& context);
// Writes one file per segment (segmentFileName), each where its bone_segment entity moves it.
ReportJson makeOsteotomy(const OsteotomyProduct& product, const ProductContext& context);
// Writes the PDF, SVG and STL of a strip_template entity's template.
ReportJson makeStripTemplate(const StripTemplateProduct& product, const ProductContext& context);

// The plate over an implant design's defect, and the die from a plate written earlier in the run.
ReportJson makePlate(const PlateProduct& product, const ProductContext& context);
ReportJson makeDie(const DieProduct& product, const ProductContext& context);

// The outer table from slice contours; an .obj file keeps its quads.
ReportJson makeOuterSurface(const OuterSurfaceProduct& product, const ProductContext& context);

// The figures of a mesh as they appear in every report.
ReportJson statisticsJson(const MeshStatistics& stats);

}  // namespace calvaria::detail
