#pragma once
// Internal: one function per product type. Each reads its input, writes its file into the output
// folder and returns its entry for report.json. Later product types add a maker here.

#include <nlohmann/json.hpp>

#include <map>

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
  // The meshes of this run by id: what earlier products made (a defect's removed bone under
  // "<id>/piece"), and the mesh inputs read so far.
  std::map<std::string, TriMesh>& made;
};

// The mesh an earlier product of the run made, or a mesh input (read once).
const TriMesh& sourceMesh(const std::string& id, const ProductContext& context);

// Each maker returns the product's report entry and, for products that make a mesh, leaves it in
// context.made for the products after it.
ReportJson makeCleanMesh(const CleanMeshProduct& product, const ProductContext& context);
ReportJson makeMeshFromVolume(const MeshFromVolumeProduct& product, const ProductContext& context);
ReportJson makeDefect(const DefectProduct& product, const ProductContext& context);
ReportJson makeImplant(const ImplantProduct& product, const ProductContext& context);
// Writes one file per segment (segmentFileName) and leaves them in context.made as "<id>/<n>",
// moved; each segment a bone_segment entity names also unmoved, under unmovedSegmentKey.
ReportJson makeOsteotomy(const OsteotomyProduct& product, const ProductContext& context);
// Writes the PDF, SVG and STL of a strip_template entity's template.
ReportJson makeStripTemplate(const StripTemplateProduct& product, const ProductContext& context);

// Where a bone_segment entity's segment, where the cut left it, is kept in context.made.
inline std::string unmovedSegmentKey(const std::string& segmentId) { return "bone_segment:" + segmentId; }

// The figures of a mesh as they appear in every report.
ReportJson statisticsJson(const MeshStatistics& stats);

}  // namespace calvaria::detail
