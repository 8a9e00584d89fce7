#include <fmt/format.h>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/osteotomy_cuts.hpp"
#include "calvaria/planning/surface_index.hpp"
#include "../cut_report_object.hpp"
#include "../report_numbers.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {
namespace {

// The bone_segment entities of this osteotomy, each matched to the segment that contains its seed.
std::vector<const BoneSegmentEntity*> segmentsNamed(const OsteotomyProduct& product, const Plan& plan, const BoneCut& cut) {
  std::vector<const BoneSegmentEntity*> named(cut.segments.size(), nullptr);
  std::vector<std::optional<SurfaceIndex>> indexes(cut.segments.size());
  for (const Entity& entity : plan.entities) {
    const auto* segment = std::get_if<BoneSegmentEntity>(&entity);
    if (!segment || segment->osteotomy != product.id) continue;
    bool found = false;
    for (std::size_t k = 0; k < cut.segments.size() && !found; ++k) {
      if (!indexes[k]) indexes[k].emplace(cut.segments[k]);
      if (!indexes[k]->contains(segment->seed)) continue;
      if (named[k]) throw Error(fmt::format("bone segments '{}' and '{}' have their seeds in the same segment of osteotomy '{}'",
                                            named[k]->id, segment->id, product.id));
      named[k] = segment, found = true;
    }
    if (!found)
      throw Error(fmt::format("bone segment '{}': its seed ({:.1f}, {:.1f}, {:.1f}) lies in no segment of osteotomy '{}'", segment->id,
                              segment->seed.x(), segment->seed.y(), segment->seed.z(), product.id));
  }
  return named;
}

}  // namespace

ReportJson makeOsteotomy(const OsteotomyProduct& product, const ProductContext& context) {
  const TriMesh& bone = sourceMesh(product.input, context);
  const OsteotomyCuts cuts = osteotomyCuts(product, context.plan);
  BoneCut cut;
  try {
    cut = cutBone(bone, cuts.planes, cuts.paths, cuts.options);
  } catch (const Error& error) {
    throw Error(fmt::format("osteotomy '{}' of '{}': {}", product.id, product.input, error.what()));
  }
  if (context.progress) context.progress(0.7);
  const std::vector<const BoneSegmentEntity*> named = segmentsNamed(product, context.plan, cut);

  CutReportInputs inputs{product.input, cuts.planes, cuts.paths, cuts.options, signedVolume(bone), {}};
  for (std::size_t k = 0; k < cut.segments.size(); ++k) inputs.segmentFiles.push_back(segmentFileName(product, k + 1));
  ReportJson entry = cutReportObject(inputs, cut);
  entry.erase("input");
  entry["planes"] = product.planes;
  if (!product.paths.empty()) entry["paths"] = product.paths;
  for (std::size_t k = 0; k < cut.segments.size(); ++k) {
    TriMesh segment = std::move(cut.segments[k]);
    if (const BoneSegmentEntity* entity = named[k]) {
      const Eigen::AngleAxisd turn(entity->rotation);
      entry["segments"][k]["segment"] = entity->id;
      context.made[unmovedSegmentKey(entity->id)] = segment;
      entry["segments"][k]["moved"] = {{"translation_mm", roundedPoint(entity->translation)},
                                       {"rotation_deg", rounded(turn.angle() * 180.0 / EIGEN_PI, 1e-3)}};
      transformMesh(segment, entity->rotation.toRotationMatrix(), entity->translation);
    }
    writeMesh(context.outputFolder / inputs.segmentFiles[k], segment);
    context.made[product.id + "/" + std::to_string(k + 1)] = std::move(segment);
  }
  return entry;
}

}  // namespace calvaria::detail
