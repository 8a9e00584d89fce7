#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"
#include "calvaria/planning/plan/plan_run.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makeMeshFromVolume(const MeshFromVolumeProduct& product, const ProductContext& context) {
  const PlanInput& input = *context.plan.findInput(product.input);
  const Volume volume = readVolume(resolveInputPath(context.planFile, input), volumeReadOptions(input));
  MeshFromVolumeOptions options = meshFromVolumeOptions(product, volume);
  options.progress = [&](double f) {
    if (context.progress) context.progress(0.9 * f);
  };
  MeshFromVolumeResult result = meshFromVolume(volume, options);
  writeMesh(context.outputFolder / product.file, result.mesh);

  ReportJson entry;
  entry["parameters"] = {{"iso", options.iso},
                         {"smoothing_sigma_mm", product.smoothingSigmaMm},
                         {"largest_component_only", product.largestComponentOnly},
                         {"min_component_volume_mm3", product.minComponentVolumeMm3},
                         {"target_triangles", product.targetTriangles}};
  entry["volume"] = {{"size", volume.size},
                     {"spacing_mm", {volume.spacing.x(), volume.spacing.y(), volume.spacing.z()}},
                     {"scalar_type", scalarTypeName(volume.type)},
                     {"units", volume.units == VoxelUnits::Hounsfield ? "HU" : "unknown"}};
  entry["components_found"] = result.componentsFound;
  entry["components_kept"] = result.componentsKept;
  entry["statistics"] = statisticsJson(meshStatistics(result.mesh));
  context.evaluation.made(product.id, std::move(result.mesh));
  return entry;
}

}  // namespace calvaria::detail
