// Writing a plan as canonical JSON: stable key order, two-space indent, a trailing newline, and
// only the fields that differ from their defaults where the format makes them optional.

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"

namespace calvaria {
namespace {

using Json = nlohmann::ordered_json;

Json pointJson(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Json pointsJson(const std::vector<Eigen::Vector3d>& points) {
  Json list = Json::array();
  for (const Eigen::Vector3d& p : points) list.push_back(pointJson(p));
  return list;
}

Json entityJson(const Entity& entity) {
  if (const auto* point = std::get_if<ReferencePoint>(&entity))
    return {{"type", "reference_point"}, {"id", point->id}, {"name", point->name}, {"position", pointJson(point->position)}};
  if (const auto* cutting = std::get_if<CuttingPlaneEntity>(&entity)) {
    Json j{{"type", "cutting_plane"}, {"id", cutting->id}};
    if (!cutting->name.empty()) j["name"] = cutting->name;
    j["point"] = pointJson(cutting->plane.point);
    j["normal"] = pointJson(cutting->plane.normal);
    return j;
  }
  if (const auto* path = std::get_if<CutPathEntity>(&entity)) {
    Json j{{"type", "cut_path"}, {"id", path->id}};
    if (!path->name.empty()) j["name"] = path->name;
    j["points"] = pointsJson(path->points);
    j["closed"] = path->closed;
    return j;
  }
  if (const auto* measurement = std::get_if<MeasurementEntity>(&entity)) {
    Json j{{"type", "measurement"}, {"id", measurement->id}};
    if (!measurement->name.empty()) j["name"] = measurement->name;
    j["kind"] = measurement->kind == MeasurementKind::Distance ? "distance" : measurement->kind == MeasurementKind::Angle ? "angle" : "to_reference";
    j["points"] = pointsJson(measurement->points);
    if (measurement->kind == MeasurementKind::ToReference) j["reference"] = measurement->reference;
    return j;
  }
  if (const auto* segment = std::get_if<BoneSegmentEntity>(&entity)) {
    Json j{{"type", "bone_segment"}, {"id", segment->id}};
    if (!segment->name.empty()) j["name"] = segment->name;
    j["osteotomy"] = segment->osteotomy;
    j["seed"] = pointJson(segment->seed);
    if (segment->colour) j["colour"] = pointJson(*segment->colour);
    const Eigen::Quaterniond& q = segment->rotation;
    j["rotation"] = {q.w(), q.x(), q.y(), q.z()};
    j["translation"] = pointJson(segment->translation);
    return j;
  }
  if (const auto* strips = std::get_if<StripTemplateEntity>(&entity)) {
    Json j{{"type", "strip_template"}, {"id", strips->id}};
    if (!strips->name.empty()) j["name"] = strips->name;
    j["segment"] = strips->segment;
    j["main_points"] = pointsJson(strips->mainPoints);
    j["cross_points"] = pointsJson(strips->crossPoints);
    if (strips->stripWidthMm) j["strip_width_mm"] = *strips->stripWidthMm;
    if (strips->growingThresholdDegrees) j["growing_threshold_deg"] = *strips->growingThresholdDegrees;
    if (strips->outerSeed) j["outer_seed"] = pointJson(*strips->outerSeed);
    if (!strips->outerSurface.empty()) j["outer_surface"] = strips->outerSurface;
    if (!strips->references.empty()) j["references"] = strips->references;
    return j;
  }
  const auto& design = std::get<ImplantDesignEntity>(entity);
  Json j;
  j["type"] = "implant_design";
  j["id"] = design.id;
  if (!design.name.empty()) j["name"] = design.name;
  j["skull"] = design.skull;
  if (design.defectCentre) j["defect_center"] = pointJson(*design.defectCentre);
  j["template"] = referenceMethodName(design.referenceMethod);
  if (design.referenceMethod == ReferenceMethod::Mesh) j["template_mesh"] = design.referenceMesh;
  if (design.symmetryPlane) j["symmetry_plane"] = {{"point", pointJson(design.symmetryPlane->point)}, {"normal", pointJson(design.symmetryPlane->normal)}};
  if (design.plainSphere) j["plain_sphere"] = true;
  if (design.markerSpacingMm) j["marker_spacing_mm"] = *design.markerSpacingMm;
  if (design.clearanceMm) j["clearance_mm"] = *design.clearanceMm;
  if (design.thicknessMm) j["thickness_mm"] = *design.thicknessMm;
  Json smoothing = Json::object();
  if (design.smoothingRadiusMm) smoothing["radius_mm"] = *design.smoothingRadiusMm;
  if (design.borderWeight) smoothing["border_weight"] = *design.borderWeight;
  if (design.smoothingIterations) smoothing["iterations"] = *design.smoothingIterations;
  if (!smoothing.empty()) j["smoothing"] = smoothing;
  if (!design.markers.empty()) {
    j["markers"] = Json::array();
    for (const ImplantMarker& marker : design.markers)
      j["markers"].push_back({{"id", marker.id},
                              {"kind", markerKindName(marker.kind)},
                              {"side", markerSideName(marker.side)},
                              {"position", pointJson(marker.position)}});
  }
  return j;
}

Json productJson(const Product& product) {
  Json j;
  j["type"] = productType(product);
  j["id"] = productId(product);
  if (const auto* p = std::get_if<ImplantProduct>(&product)) {
    j["design"] = p->design;
    j["file"] = p->file;
    if (!p->compareWith.empty()) j["compare_with"] = p->compareWith;
    return j;
  }
  if (const auto* p = std::get_if<StripTemplateProduct>(&product)) {
    j["template"] = p->design;
    j["file"] = p->file;
    j["paper"] = paperSizeName(p->paper);
    return j;
  }
  if (const auto* p = std::get_if<PlateProduct>(&product)) {
    j["design"] = p->design;
    j["file"] = p->file;
    if (!p->outline.empty()) j["outline"] = p->outline;
    j["overlap_mm"] = p->overlapMm;
    if (!p->sideOverlaps.empty()) {
      Json sides = Json::object();
      for (const SideOverlap& side : p->sideOverlaps) sides[patientSideName(side.side)] = side.mm;
      j["overlap_by_side_mm"] = sides;
    }
    j["thickness_mm"] = p->thicknessMm;
    if (p->smoothing) j["smoothing_mm2"] = *p->smoothing;
    if (p->screwSpacingMm) j["screw_spacing_mm"] = *p->screwSpacingMm;
    if (!p->screwPositions.empty()) j["screw_positions"] = pointsJson(p->screwPositions);
    if (p->screwSpacingMm || !p->screwPositions.empty() || p->screwDiameterMm != kPlateScrewDiameterMm) j["screw_diameter_mm"] = p->screwDiameterMm;
    if (p->perforationSpacingMm) j["perforation_spacing_mm"] = *p->perforationSpacingMm;
    if (p->perforationSpacingMm || p->perforationDiameterMm != kPlatePerforationDiameterMm)
      j["perforation_diameter_mm"] = p->perforationDiameterMm;
    return j;
  }
  if (const auto* p = std::get_if<DieProduct>(&product)) {
    j["plate"] = p->plate;
    j["file"] = p->file;
    j["extension_mm"] = p->extensionMm;
    j["trench_width_mm"] = p->trenchWidthMm;
    j["trench_depth_mm"] = p->trenchDepthMm;
    j["collar_height_mm"] = p->collarHeightMm;
    j["tool_radius_mm"] = p->toolRadiusMm;
    j["blank_diameter_mm"] = p->blankDiameterMm;
    return j;
  }
  std::visit(
      [&](const auto& p) {
        using Type = std::decay_t<decltype(p)>;
        if constexpr (!std::is_same_v<Type, ImplantProduct> && !std::is_same_v<Type, StripTemplateProduct> &&
                      !std::is_same_v<Type, PlateProduct> && !std::is_same_v<Type, DieProduct>)
          j["input"] = p.input;
        j["file"] = p.file;
      },
      product);
  if (const auto* m = std::get_if<MeshFromVolumeProduct>(&product)) {
    if (m->iso) j["iso"] = *m->iso;
    j["smoothing_sigma_mm"] = m->smoothingSigmaMm;
    j["largest_component_only"] = m->largestComponentOnly;
    j["min_component_volume_mm3"] = m->minComponentVolumeMm3;
    j["target_triangles"] = m->targetTriangles;
  }
  if (const auto* s = std::get_if<OuterSurfaceProduct>(&product)) {
    const OuterSurfaceProduct plain;
    if (s->threshold) j["threshold"] = *s->threshold;
    j["accuracy_mm"] = s->accuracyMm;
    j["points_per_spline"] = s->pointsPerSpline;
    if (s->outerPoints != plain.outerPoints) j["outer_points"] = s->outerPoints;
    if (s->sliceSpacingMm != plain.sliceSpacingMm) j["slice_spacing_mm"] = s->sliceSpacingMm;
    if (s->lowestMm) j["lowest_mm"] = *s->lowestMm;
    if (s->highestMm) j["highest_mm"] = *s->highestMm;
    if (s->loopSearchCentre) {
      j["loop_search_center"] = pointJson(*s->loopSearchCentre);
      j["loop_search_radius_mm"] = s->loopSearchRadiusMm;
    }
  }
  if (const auto* o = std::get_if<OsteotomyProduct>(&product)) {
    j["planes"] = o->planes;
    if (!o->paths.empty()) j["paths"] = o->paths;
    j["kerf_mm"] = o->kerfMm;
  }
  if (const auto* d = std::get_if<DefectProduct>(&product)) {
    j["piece_file"] = d->pieceFile;
    j["center"] = pointJson(d->centre);
    j["radius_mm"] = d->radius;
    j["shape"] = d->shape;
    if (d->depthMm) j["depth_mm"] = *d->depthMm;
    const DefectProduct plain;  // the wall and outline fields only where they differ from a plain trephine cut
    if (d->bevelDegrees != plain.bevelDegrees) j["bevel_deg"] = d->bevelDegrees;
    if (d->raggedMm != plain.raggedMm) j["ragged_mm"] = d->raggedMm;
    if (d->aspect != plain.aspect) j["aspect"] = d->aspect;
    if (d->orientationDegrees != plain.orientationDegrees) j["orientation_deg"] = d->orientationDegrees;
    if (d->irregularity != plain.irregularity) j["irregularity"] = d->irregularity;
    if (d->seed != plain.seed) j["seed"] = d->seed;
  }
  return j;
}

}  // namespace

std::string formatPlan(const Plan& plan) {
  Json json;
  json["calvaria_plan"] = kPlanFormatVersion;
  json["id"] = plan.id;
  if (!plan.title.empty()) json["title"] = plan.title;
  json["date"] = plan.date;
  json["next_entity_number"] = plan.nextEntityNumber;
  json["inputs"] = Json::array();
  for (const PlanInput& input : plan.inputs) {
    Json j;
    j["id"] = input.id;
    j["kind"] = input.kind == InputKind::Mesh ? "mesh" : "volume";
    j["path"] = input.path.generic_string();
    if (input.sha256) j["sha256"] = *input.sha256;
    if (!input.series.empty()) j["series"] = input.series;
    if (!input.segment.empty()) j["segment"] = input.segment;
    json["inputs"].push_back(j);
  }
  json["parameters"] = {{"weld_tolerance_mm", plan.parameters.weldToleranceMm}};
  json["entities"] = Json::array();
  for (const Entity& entity : plan.entities) json["entities"].push_back(entityJson(entity));
  json["products"] = Json::array();
  for (const Product& product : plan.products) json["products"].push_back(productJson(product));
  return json.dump(2) + "\n";
}

void savePlan(const Plan& plan, const std::filesystem::path& file) { writeFileAtomically(file, formatPlan(plan)); }

}  // namespace calvaria
