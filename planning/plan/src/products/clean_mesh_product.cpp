#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makeCleanMesh(const CleanMeshProduct& product, const ProductContext& context) {
  const PlanInput& input = *context.plan.findInput(product.input);
  TriMesh mesh = readMesh(resolveInputPath(context.planFile, input));
  const MeshStatistics before = meshStatistics(mesh);
  if (context.progress) context.progress(0.3);

  const double tolerance = context.plan.parameters.weldToleranceMm;
  const WeldResult weld = weldVertices(mesh, tolerance);
  mesh = weld.mesh;
  const std::vector<int> degenerate = degenerateFaces(mesh);
  removeFaces(mesh, degenerate);
  const std::size_t unused = removeUnusedVertices(mesh);
  const OrientResult orientation = orientConsistently(mesh);
  if (context.progress) context.progress(0.7);

  writeMesh(context.outputFolder / product.file, mesh);
  ReportJson entry;
  entry["parameters"] = {{"weld_tolerance_mm", tolerance}};
  entry["repairs"] = {{"merged_vertices", weld.mergedVertices},
                      {"collapsed_faces", weld.collapsedFaces},
                      {"degenerate_faces_removed", degenerate.size()},
                      {"unused_vertices_removed", unused},
                      {"faces_flipped", orientation.flippedFaces},
                      {"orientable", orientation.orientable}};
  entry["input_statistics"] = statisticsJson(before);
  entry["statistics"] = statisticsJson(meshStatistics(mesh));
  context.evaluation.made(product.id, std::move(mesh));
  return entry;
}

}  // namespace calvaria::detail
