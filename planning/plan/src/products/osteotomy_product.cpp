#include <fmt/format.h>

#include "calvaria/planning/common/report_numbers.hpp"
#include "calvaria/planning/cutting/cut_report_object.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makeOsteotomy(const OsteotomyProduct& product, const ProductContext& context) {
  const EvaluatedOsteotomy& osteotomy = context.evaluation.osteotomy(context.plan, product);
  if (context.progress) context.progress(0.7);

  CutReportInputs inputs{product.input, osteotomy.cuts.planes, osteotomy.cuts.paths, osteotomy.cuts.options, signedVolume(*osteotomy.bone), {}};
  for (const EvaluatedSegment& segment : osteotomy.segments) inputs.segmentFiles.push_back(segmentFileName(product, segment.number));
  ReportJson entry = cutReportObject(inputs, *osteotomy.cut);
  entry.erase("input");
  entry["planes"] = product.planes;
  if (!product.paths.empty()) entry["paths"] = product.paths;
  for (std::size_t k = 0; k < osteotomy.segments.size(); ++k) {
    const EvaluatedSegment& evaluated = osteotomy.segments[k];
    TriMesh segment = *evaluated.mesh;
    if (const BoneSegmentEntity* entity = evaluated.entity) {
      const Eigen::AngleAxisd turn(entity->rotation);
      entry["segments"][k]["segment"] = entity->id;
      entry["segments"][k]["moved"] = {{"translation_mm", roundedPoint(entity->translation)},
                                       {"rotation_deg", rounded(turn.angle() * 180.0 / EIGEN_PI, 1e-3)}};
      transformMesh(segment, entity->rotation.toRotationMatrix(), entity->translation);
    }
    writeMesh(context.outputFolder / inputs.segmentFiles[k], segment);
  }
  return entry;
}

}  // namespace calvaria::detail
