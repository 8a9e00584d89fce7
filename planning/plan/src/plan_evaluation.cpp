#include "calvaria/planning/plan/plan_evaluation.hpp"

#include <fmt/format.h>

#include <optional>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/plan/plan_run.hpp"
#include "calvaria/planning/plan/implant_plan.hpp"

namespace calvaria {
namespace {

// A strip template's fields that shape it; its id, name and what its printout measures from do not.
StripTemplateEntity layoutOf(const StripTemplateEntity& entity) {
  StripTemplateEntity layout = entity;
  layout.id.clear(), layout.name.clear(), layout.references.clear();
  return layout;
}

// An implant design's fields that shape it; its id and name do not.
ImplantDesignEntity designOf(const ImplantDesignEntity& entity) {
  ImplantDesignEntity design = entity;
  design.id.clear(), design.name.clear();
  return design;
}

}  // namespace

std::vector<const BoneSegmentEntity*> segmentEntities(const Plan& plan, const OsteotomyProduct& osteotomy,
                                                      std::span<const SurfaceIndex* const> segments, bool moved) {
  std::vector<const BoneSegmentEntity*> named(segments.size(), nullptr);
  for (const Entity& entity : plan.entities) {
    const auto* segment = std::get_if<BoneSegmentEntity>(&entity);
    if (!segment || segment->osteotomy != osteotomy.id) continue;
    const Eigen::Vector3d seed = moved ? Eigen::Vector3d(segment->pose() * segment->seed) : segment->seed;
    bool found = false;
    for (std::size_t k = 0; k < segments.size() && !found; ++k) {
      if (!segments[k]->contains(seed)) continue;
      if (named[k]) throw Error(fmt::format("bone segments '{}' and '{}' have their seeds in the same segment of osteotomy '{}'",
                                            named[k]->id, segment->id, osteotomy.id));
      named[k] = segment, found = true;
    }
    if (!found)
      throw Error(fmt::format("bone segment '{}': its seed ({:.1f}, {:.1f}, {:.1f}) lies in no segment of osteotomy '{}'", segment->id,
                              segment->seed.x(), segment->seed.y(), segment->seed.z(), osteotomy.id));
  }
  return named;
}

const EvaluatedSegment* EvaluatedOsteotomy::segmentOf(const std::string& entityId) const {
  for (const EvaluatedSegment& segment : segments)
    if (segment.entity && segment.entity->id == entityId) return &segment;
  return nullptr;
}

PlanEvaluation::PlanEvaluation(std::filesystem::path planFile) : planFile_(std::move(planFile)) {}

std::shared_ptr<const TriMesh> PlanEvaluation::mesh(const Plan& plan, const std::string& id) {
  if (const auto made = madeMeshes_.find(id); made != madeMeshes_.end()) return made->second;
  if (const auto defect = defects_.find(id); defect != defects_.end()) return {defect->second, &defect->second->defective};
  const PlanInput* input = plan.findInput(id);
  if (!input || input->kind != InputKind::Mesh) throw Error(fmt::format("'{}' is no mesh input of the plan and no mesh made before", id));
  const std::filesystem::path file = resolveInputPath(planFile_, *input);
  auto& [readFrom, mesh] = inputs_[id];
  if (!mesh || readFrom != file) mesh = std::make_shared<const TriMesh>(readMesh(file)), readFrom = file;
  return mesh;
}

MeshFromVolumeOptions meshFromVolumeOptions(const MeshFromVolumeProduct& product, const Volume& volume) {
  MeshFromVolumeOptions options;
  options.iso = product.iso.value_or(defaultBoneThreshold(volume));
  options.smoothingSigmaMm = product.smoothingSigmaMm;
  options.largestComponentOnly = product.largestComponentOnly;
  options.minComponentVolume = product.minComponentVolumeMm3;
  options.targetTriangles = static_cast<std::size_t>(product.targetTriangles);
  return options;
}

std::shared_ptr<const TriMesh> PlanEvaluation::surface(const Plan& plan, const MeshFromVolumeProduct& product) {
  if (const auto made = madeMeshes_.find(product.id); made != madeMeshes_.end()) return made->second;
  const PlanInput* input = plan.findInput(product.input);
  if (!input || input->kind != InputKind::Volume) throw Error(fmt::format("mesh_from_volume '{}': '{}' is no volume input of the plan", product.id, product.input));
  const Volume volume = readVolume(resolveInputPath(planFile_, *input), volumeReadOptions(*input));
  made(product.id, meshFromVolume(volume, meshFromVolumeOptions(product, volume)).mesh);
  return madeMeshes_[product.id];
}

OuterBoneSurface PlanEvaluation::outerBoneSurfaceOf(const Plan& plan, const OuterSurfaceProduct& product,
                                                    const std::function<void(double, const char*)>& progress) {
  OuterBoneSurfaceOptions options;
  options.spline.maximumDeviationMm = product.accuracyMm;
  options.pointsPerSpline = product.pointsPerSpline;
  options.filter.outerPoints = product.outerPoints;
  options.lowestMm = product.lowestMm;
  options.highestMm = product.highestMm;
  options.filter.loopSearchCentre = product.loopSearchCentre;
  options.filter.loopSearchRadiusMm = product.loopSearchRadiusMm;
  options.progress = progress;
  const PlanInput* input = plan.findInput(product.input);
  try {
    if (input && input->kind == InputKind::Volume) {
      const Volume volume = readVolume(resolveInputPath(planFile_, *input), volumeReadOptions(*input));
      options.contours.threshold = product.threshold.value_or(defaultBoneThreshold(volume));
      return outerBoneSurface(volume, options);
    }
    return outerBoneSurface(contoursFromMesh(*mesh(plan, product.input), {Eigen::Vector3d::UnitZ(), product.sliceSpacingMm}), options);
  } catch (const FileError&) {
    throw;
  } catch (const Error& error) {
    throw Error(fmt::format("outer_surface '{}': {}", product.id, error.what()));
  }
}

std::shared_ptr<const TriMesh> PlanEvaluation::outerSurface(const Plan& plan, const OuterSurfaceProduct& product) {
  if (const auto made = madeMeshes_.find(product.id); made != madeMeshes_.end()) return made->second;
  made(product.id, outerBoneSurfaceOf(plan, product).mesh.triangulated());
  return madeMeshes_[product.id];
}

void PlanEvaluation::made(const std::string& productId, TriMesh mesh) {
  madeMeshes_[productId] = std::make_shared<const TriMesh>(std::move(mesh));
}

void PlanEvaluation::made(const std::string& productId, DefectResult defect) {
  defects_[productId] = std::make_shared<const DefectResult>(std::move(defect));
}

const DefectResult& PlanEvaluation::defect(const std::string& productId) const {
  const auto found = defects_.find(productId);
  if (found == defects_.end()) throw Error(fmt::format("defect '{}' has not been made", productId));
  return *found->second;
}

const EvaluatedOsteotomy& PlanEvaluation::osteotomy(const Plan& plan, const OsteotomyProduct& product) {
  std::shared_ptr<const TriMesh> bone = mesh(plan, product.input);
  const auto held = heldCuts_.find(product.id);
  OsteotomyCuts cuts = held != heldCuts_.end() ? held->second : osteotomyCuts(product, plan);
  CutEntry& entry = cuts_[product.id];
  if (!entry.cut || entry.bone != bone || !(entry.cuts == cuts)) {
    entry = {};
    try {
      entry.cut = std::make_shared<const BoneCut>(cutBone(*bone, cuts.planes, cuts.paths, cuts.options));
    } catch (const Error& error) {
      cuts_.erase(product.id);
      throw Error(fmt::format("osteotomy '{}' of '{}': {}", product.id, product.input, error.what()));
    }
    entry.bone = bone, entry.cuts = cuts;
    for (const TriMesh& segment : entry.cut->segments) entry.indexes.push_back(std::make_shared<const SurfaceIndex>(segment));
  }
  std::vector<const SurfaceIndex*> indexes;
  for (const auto& index : entry.indexes) indexes.push_back(index.get());
  // Named again at every call: the entities may have been edited, the cut not.
  const std::vector<const BoneSegmentEntity*> named = segmentEntities(plan, product, indexes);
  EvaluatedOsteotomy& evaluated = osteotomies_[product.id];
  evaluated = {&product, entry.bone, std::move(cuts), entry.cut, {}};
  for (std::size_t k = 0; k < named.size(); ++k)
    evaluated.segments.push_back({k + 1, &entry.cut->segments[k], entry.indexes[k], named[k]});
  return evaluated;
}

EvaluatedTemplate PlanEvaluation::stripTemplate(const Plan& plan, const StripTemplateEntity& entity) {
  const std::string what = fmt::format("strip template '{}'", entity.id);
  const auto* segmentEntity = std::get_if<BoneSegmentEntity>(plan.findEntity(entity.segment));
  if (!segmentEntity) throw Error(fmt::format("{}: '{}' is no bone segment of the plan", what, entity.segment));
  const auto* product = std::get_if<OsteotomyProduct>(plan.findProduct(segmentEntity->osteotomy));
  if (!product) throw Error(fmt::format("{}: its segment '{}' was not cut out by osteotomy '{}'", what, segmentEntity->id, segmentEntity->osteotomy));
  const EvaluatedOsteotomy& osteotomy = this->osteotomy(plan, *product);
  const EvaluatedSegment* segment = osteotomy.segmentOf(segmentEntity->id);
  if (!segment) throw Error(fmt::format("{}: its segment '{}' was not cut out by osteotomy '{}'", what, segmentEntity->id, segmentEntity->osteotomy));

  TemplateEntry& entry = templates_[entity.id];
  const StripTemplateEntity layout = layoutOf(entity);
  if (entry.cut != osteotomy.cut || entry.segment != segment->number || !(entry.entity == layout)) {
    entry = {osteotomy.cut, segment->number, layout, nullptr, ""};
    try {
      std::shared_ptr<const TriMesh> outerBone;
      if (!entity.outerSurface.empty())
        if (const auto* outer = std::get_if<OuterSurfaceProduct>(plan.findProduct(entity.outerSurface))) outerBone = outerSurface(plan, *outer);
      entry.made = std::make_shared<const SegmentTemplate>(
          templateOnSegment(entity, *segment->mesh, boundingBoxCentre(*osteotomy.bone), osteotomy.cuts, outerBone.get()));
    } catch (const Error& error) {
      entry.problem = fmt::format("{} on segment '{}': {}", what, segmentEntity->id, error.what());
    }
  }
  // A layout that cannot be made is not tried again until it changes.
  if (!entry.made) throw Error(entry.problem);
  return {entry.made, segment->number, segment->pose()};
}

std::shared_ptr<const ImplantDesign> PlanEvaluation::implant(const Plan& plan, const ImplantDesignEntity& entity) {
  std::shared_ptr<const TriMesh> skull = mesh(plan, entity.skull);
  ImplantEntry& entry = implants_[entity.id];
  const ImplantDesignEntity design = designOf(entity);
  if (!entry.design || entry.skull != skull || !(entry.entity == design)) {
    entry = {};
    const ImplantDesignOptions options = implantDesignOptions(entity, plan, planFile_);
    entry.design = std::make_shared<const ImplantDesign>(designImplant(*skull, options));
    entry.skull = skull, entry.entity = design;
  }
  return entry.design;
}

}  // namespace calvaria
