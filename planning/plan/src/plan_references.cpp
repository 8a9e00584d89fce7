// The checks of a plan as a whole, after each field has been read: ids unique across inputs,
// entities, markers and products; every id a field names exists and is of the right kind; products
// take only meshes made before them; no two products write the same file.

#include <set>

#include "calvaria/planning/common/error.hpp"
#include "plan_references.hpp"

namespace calvaria {

void checkPlanReferences(const Plan& plan, const std::filesystem::path& file) {
  std::set<std::string> ids, outputs, meshesSoFar;
  const auto claim = [&](const std::string& id, const std::string& where) {
    if (id.empty()) throw PlanError(file, where, "an id must not be empty");
    if (!ids.insert(id).second) throw PlanError(file, where, "the id \"" + id + "\" is used twice");
  };
  for (std::size_t i = 0; i < plan.inputs.size(); ++i) claim(plan.inputs[i].id, indexed("inputs", i) + ".id");
  for (std::size_t i = 0; i < plan.entities.size(); ++i) {
    claim(entityId(plan.entities[i]), indexed("entities", i) + ".id");
    if (const auto* design = std::get_if<ImplantDesignEntity>(&plan.entities[i]))
      for (std::size_t m = 0; m < design->markers.size(); ++m)
        claim(design->markers[m].id, indexed(indexed("entities", i) + ".markers", m) + ".id");
  }
  for (const PlanInput& input : plan.inputs)
    if (input.kind == InputKind::Mesh) meshesSoFar.insert(input.id);
  for (std::size_t i = 0; i < plan.products.size(); ++i) claim(productId(plan.products[i]), indexed("products", i) + ".id");

  auto requireInput = [&](const std::string& id, InputKind wanted, const std::string& where) {
    const PlanInput* input = plan.findInput(id);
    if (!input) throw PlanError(file, where, "names no input of this plan: \"" + id + "\"");
    if (input->kind != wanted)
      throw PlanError(file, where, "\"" + id + "\" is a " + (input->kind == InputKind::Mesh ? "mesh" : "volume") +
                                       ", this needs a " + (wanted == InputKind::Mesh ? "mesh" : "volume"));
  };
  // A mesh comes from a mesh input or from a product listed earlier that makes one.
  auto requireMesh = [&](const std::string& id, const std::string& where) {
    if (meshesSoFar.count(id)) return;
    if (plan.findProduct(id))
      throw PlanError(file, where, "\"" + id + "\" is not a mesh made before this product (list it earlier)");
    requireInput(id, InputKind::Mesh, where);
  };
  for (std::size_t i = 0; i < plan.entities.size(); ++i)
    if (const auto* measurement = std::get_if<MeasurementEntity>(&plan.entities[i]); measurement && measurement->kind == MeasurementKind::ToReference) {
      const Entity* reference = plan.findEntity(measurement->reference);
      if (!reference || !std::holds_alternative<ReferencePoint>(*reference))
        throw PlanError(file, indexed("entities", i) + ".reference", "names no reference_point entity of this plan: \"" + measurement->reference + "\"");
    }
  for (std::size_t i = 0; i < plan.products.size(); ++i) {
    const std::string where = indexed("products", i);
    const Product& product = plan.products[i];
    if (const auto* p = std::get_if<CleanMeshProduct>(&product)) requireInput(p->input, InputKind::Mesh, where + ".input");
    if (const auto* p = std::get_if<MeshFromVolumeProduct>(&product)) requireInput(p->input, InputKind::Volume, where + ".input");
    if (const auto* p = std::get_if<DefectProduct>(&product)) requireMesh(p->input, where + ".input");
    if (const auto* p = std::get_if<OuterSurfaceProduct>(&product)) {
      const PlanInput* input = plan.findInput(p->input);
      if (input && input->kind == InputKind::Volume) {
        if (p->sliceSpacingMm != OuterSurfaceProduct{}.sliceSpacingMm)
          throw PlanError(file, where + ".slice_spacing_mm", "is for a mesh input; a volume is contoured slice by slice");
      } else {
        requireMesh(p->input, where + ".input");
        if (p->threshold) throw PlanError(file, where + ".threshold", "is for a volume input; a mesh is resliced as it is");
      }
    }
    if (const auto* p = std::get_if<OsteotomyProduct>(&product)) {
      requireMesh(p->input, where + ".input");
      for (std::size_t k = 0; k < p->planes.size(); ++k) {
        const Entity* entity = plan.findEntity(p->planes[k]);
        if (!entity || !std::holds_alternative<CuttingPlaneEntity>(*entity))
          throw PlanError(file, indexed(where + ".planes", k), "names no cutting_plane entity of this plan: \"" + p->planes[k] + "\"");
      }
      for (std::size_t k = 0; k < p->paths.size(); ++k) {
        const Entity* entity = plan.findEntity(p->paths[k]);
        if (!entity || !std::holds_alternative<CutPathEntity>(*entity))
          throw PlanError(file, indexed(where + ".paths", k), "names no cut_path entity of this plan: \"" + p->paths[k] + "\"");
      }
    }
    if (const auto* p = std::get_if<ImplantProduct>(&product)) {
      const Entity* entity = plan.findEntity(p->design);
      if (!entity || !std::holds_alternative<ImplantDesignEntity>(*entity))
        throw PlanError(file, where + ".design", "names no implant_design entity of this plan: \"" + p->design + "\"");
      const auto& design = std::get<ImplantDesignEntity>(*entity);
      requireMesh(design.skull, "entity " + design.id + ".skull (used by " + where + ")");
      if (design.referenceMethod == ReferenceMethod::Mesh) requireInput(design.referenceMesh, InputKind::Mesh, "entity " + design.id + ".template_mesh");
      if (!p->compareWith.empty()) {
        const Product* truth = plan.findProduct(p->compareWith);
        if (!truth || !std::holds_alternative<DefectProduct>(*truth) || !meshesSoFar.count(p->compareWith))
          throw PlanError(file, where + ".compare_with", "names no defect product listed before this one: \"" + p->compareWith + "\"");
      }
    }
    if (const auto* p = std::get_if<PlateProduct>(&product)) {
      const Entity* entity = plan.findEntity(p->design);
      if (!entity || !std::holds_alternative<ImplantDesignEntity>(*entity))
        throw PlanError(file, where + ".design", "names no implant_design entity of this plan: \"" + p->design + "\"");
      requireMesh(std::get<ImplantDesignEntity>(*entity).skull, "entity " + p->design + ".skull (used by " + where + ")");
      if (!p->outline.empty()) {
        const Entity* path = plan.findEntity(p->outline);
        if (!path || !std::holds_alternative<CutPathEntity>(*path))
          throw PlanError(file, where + ".outline", "names no cut_path entity of this plan: \"" + p->outline + "\"");
        if (!std::get<CutPathEntity>(*path).closed)
          throw PlanError(file, where + ".outline", "the cut_path \"" + p->outline + "\" is open; a plate's outline is a closed curve round the defect");
        if (!p->sideOverlaps.empty())
          throw PlanError(file, where + ".overlap_by_side_mm", "is not read with an outline (the outline sets the overlap)");
      }
    }
    if (const auto* p = std::get_if<DieProduct>(&product)) {
      const bool plateBefore = std::any_of(plan.products.begin(), plan.products.begin() + static_cast<std::ptrdiff_t>(i), [&](const Product& earlier) {
        return productId(earlier) == p->plate && std::holds_alternative<PlateProduct>(earlier);
      });
      if (!plateBefore) throw PlanError(file, where + ".plate", "names no plate product listed before this one: \"" + p->plate + "\"");
    }
    if (const auto* p = std::get_if<StripTemplateProduct>(&product)) {
      const Entity* entity = plan.findEntity(p->design);
      if (!entity || !std::holds_alternative<StripTemplateEntity>(*entity))
        throw PlanError(file, where + ".template", "names no strip_template entity of this plan: \"" + p->design + "\"");
      const auto& strips = std::get<StripTemplateEntity>(*entity);
      const Entity* segment = plan.findEntity(strips.segment);
      if (!segment || !std::holds_alternative<BoneSegmentEntity>(*segment))
        throw PlanError(file, "entity " + strips.id + ".segment", "names no bone_segment entity of this plan: \"" + strips.segment + "\"");
      if (!strips.outerSurface.empty()) {
        const Product* outer = plan.findProduct(strips.outerSurface);
        if (!outer || !std::holds_alternative<OuterSurfaceProduct>(*outer))
          throw PlanError(file, "entity " + strips.id + ".outer_surface", "names no outer_surface product of this plan: \"" + strips.outerSurface + "\"");
      }
      const std::string& osteotomy = std::get<BoneSegmentEntity>(*segment).osteotomy;
      const bool cutBefore = std::any_of(plan.products.begin(), plan.products.begin() + static_cast<std::ptrdiff_t>(i),
                                         [&](const Product& earlier) { return productId(earlier) == osteotomy; });
      if (!cutBefore)
        throw PlanError(file, where + ".template", "its segment \"" + strips.segment + "\" is cut out by osteotomy \"" + osteotomy +
                                                       "\", which must be listed before this product");
      for (std::size_t k = 0; k < strips.references.size(); ++k) {
        const Entity* reference = plan.findEntity(strips.references[k]);
        const bool otherTemplate = reference && std::holds_alternative<StripTemplateEntity>(*reference) && strips.references[k] != strips.id;
        if (!reference || !(std::holds_alternative<ReferencePoint>(*reference) || otherTemplate))
          throw PlanError(file, indexed("entity " + strips.id + ".references", k),
                          "names no reference_point or other strip_template entity of this plan: \"" + strips.references[k] + "\"");
        if (otherTemplate) {
          const auto& other = std::get<StripTemplateEntity>(*reference);
          const Entity* otherSegment = plan.findEntity(other.segment);
          if (!otherSegment || !std::holds_alternative<BoneSegmentEntity>(*otherSegment) ||
              !std::any_of(plan.products.begin(), plan.products.begin() + static_cast<std::ptrdiff_t>(i), [&](const Product& earlier) {
                return productId(earlier) == std::get<BoneSegmentEntity>(*otherSegment).osteotomy;
              }))
            throw PlanError(file, indexed("entity " + strips.id + ".references", k),
                            "the template \"" + other.id + "\" must lie on a segment cut out before this product");
        }
      }
    }
    for (const auto& [key, name] : productOutputFiles(product))
      if (!outputs.insert(name).second) throw PlanError(file, where + "." + key, "another product already writes \"" + name + "\"");
    // An implant, a template, a plate, a die or an outer surface (open below) is not bone to build on; an
    // osteotomy makes several meshes, not one.
    if (!std::holds_alternative<ImplantProduct>(product) && !std::holds_alternative<OsteotomyProduct>(product) &&
        !std::holds_alternative<StripTemplateProduct>(product) && !std::holds_alternative<PlateProduct>(product) &&
        !std::holds_alternative<DieProduct>(product) && !std::holds_alternative<OuterSurfaceProduct>(product))
      meshesSoFar.insert(productId(product));
  }
  for (std::size_t i = 0; i < plan.entities.size(); ++i)
    if (const auto* segment = std::get_if<BoneSegmentEntity>(&plan.entities[i])) {
      const Product* cut = plan.findProduct(segment->osteotomy);
      if (!cut || !std::holds_alternative<OsteotomyProduct>(*cut))
        throw PlanError(file, indexed("entities", i) + ".osteotomy", "names no osteotomy product of this plan: \"" + segment->osteotomy + "\"");
    }
}

}  // namespace calvaria
