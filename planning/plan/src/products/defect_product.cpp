#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makeDefect(const DefectProduct& product, const ProductContext& context) {
  DefectSpec spec;
  spec.centre = product.centre;
  spec.radius = product.radius;
  spec.shape = product.shape == "sphere" ? DefectShape::Sphere : DefectShape::Cylinder;
  if (product.depthMm) spec.cylinderHalfLength = *product.depthMm;
  spec.bevelDegrees = product.bevelDegrees;
  spec.raggedness = product.raggedMm;
  spec.aspect = product.aspect;
  spec.orientationDegrees = product.orientationDegrees;
  spec.irregularity = product.irregularity;
  spec.seed = product.seed;
  DefectResult defect = makeDefect(sourceMesh(product.input, context), spec);
  if (context.progress) context.progress(0.8);
  writeMesh(context.outputFolder / product.file, defect.defective);
  writeMesh(context.outputFolder / product.pieceFile, defect.piece);

  ReportJson entry;
  entry["piece_file"] = product.pieceFile;
  entry["parameters"] = {{"center", {spec.centre.x(), spec.centre.y(), spec.centre.z()}},
                         {"radius_mm", spec.radius},
                         {"shape", product.shape},
                         {"depth_mm", spec.cylinderHalfLength},
                         {"bevel_deg", spec.bevelDegrees},
                         {"ragged_mm", spec.raggedness},
                         {"aspect", spec.aspect},
                         {"orientation_deg", spec.orientationDegrees},
                         {"irregularity", spec.irregularity},
                         {"seed", spec.seed}};
  entry["axis"] = {defect.axis.x(), defect.axis.y(), defect.axis.z()};
  entry["removed_volume_mm3"] = defect.removedVolume;
  entry["statistics"] = statisticsJson(meshStatistics(defect.defective));
  entry["piece_statistics"] = statisticsJson(meshStatistics(defect.piece));
  context.evaluation.made(product.id, std::move(defect));
  return entry;
}

}  // namespace calvaria::detail
