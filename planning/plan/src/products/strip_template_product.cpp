// A strip_template entity made into what goes to the operating room: the outer surface of its
// segment where the cut left it, the strips on it, the 1:1 printout and the template mesh.

#include <span>

#include "calvaria/planning/common/report_numbers.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "calvaria/planning/strip_template/template_mesh.hpp"
#include "calvaria/planning/strip_template/template_printout.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {
namespace {

const char* lineName(StripLine line) { return line == kCentreLine ? "centre" : line == kLowSideLine ? "low side" : "high side"; }

// From each strip end to the nearest strip end of another template, one placed before this one.
std::vector<PositioningDistance> distancesToTemplate(std::span<const StripEnd> ends, const StripTemplateEntity& other, const ProductContext& context) {
  const SegmentTemplate& made = *context.evaluation.stripTemplate(context.plan, other).made;
  const std::vector<StripEnd> otherEnds = stripEnds(made.strips, unfoldTemplate(made.strips));
  const std::string otherName = other.name.empty() ? other.id : other.name;
  std::vector<PositioningDistance> distances;
  for (const StripEnd& end : ends) {
    const StripEnd* nearest = &otherEnds.front();
    for (const StripEnd& candidate : otherEnds)
      if ((candidate.point - end.point).norm() < (nearest->point - end.point).norm()) nearest = &candidate;
    distances.push_back({end.id, otherName + " " + nearest->id, (nearest->point - end.point).norm()});
  }
  return distances;
}

}  // namespace

ReportJson makeStripTemplate(const StripTemplateProduct& product, const ProductContext& context) {
  const auto& entity = std::get<StripTemplateEntity>(*context.plan.findEntity(product.design));
  const auto& segmentEntity = std::get<BoneSegmentEntity>(*context.plan.findEntity(entity.segment));
  const std::shared_ptr<const SegmentTemplate> laidOut = context.evaluation.stripTemplate(context.plan, entity).made;
  const SegmentTemplate& made = *laidOut;
  const OuterSurface& outer = made.outer;
  const StripTemplate& strips = made.strips;
  if (context.progress) context.progress(0.4);
  const FlatPattern pattern = unfoldTemplate(strips);
  const TriMesh mesh = stripTemplateMesh(strips);

  // The checks of the paper's figures: the flat lines keep the curves' lengths, the mesh lies on the bone.
  double longestFlatError = 0.0, farthestFromBone = 0.0;
  ReportJson stripsJson = ReportJson::array();
  for (std::size_t k = 0; k < strips.strips.size(); ++k) {
    const TemplateStrip& strip = strips.strips[k];
    ReportJson lines = ReportJson::array();
    for (const StripLine line : {kCentreLine, kLowSideLine, kHighSideLine}) {
      const FlatLine& flat = pattern.strips[k].lines[line];
      longestFlatError = std::max(longestFlatError, std::abs(flat.length() - flat.curveLengthMm));
      lines.push_back({{"line", lineName(line)}, {"curve_length_mm", rounded(flat.curveLengthMm)}, {"flat_length_mm", rounded(flat.length())}});
    }
    ReportJson stripJson{{"id", strip.id}, {"kind", strip.kind == StripKind::Horizontal ? "horizontal" : "vertical"}, {"lines", lines}};
    if (strip.kind == StripKind::Vertical) stripJson["along_main_curve_mm"] = rounded(strip.mainPosition);
    stripsJson.push_back(std::move(stripJson));
  }
  const SurfaceIndex bone(outer.surface);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (const auto on = bone.closestPoint(mesh.V.row(v).transpose())) farthestFromBone = std::max(farthestFromBone, on->distance);

  TemplatePrintout printout;
  printout.planId = context.plan.id;
  printout.planDate = context.plan.date.substr(0, 10);
  printout.segmentName = segmentEntity.name.empty() ? segmentEntity.id : segmentEntity.name;
  printout.stripWidthMm = strips.stripWidthMm;
  printout.ends = stripEnds(strips, pattern);
  printout.paper = product.paper;
  std::vector<NamedPoint> references;
  std::vector<PositioningDistance> toTemplates;
  for (const std::string& id : entity.references) {
    const Entity* reference = context.plan.findEntity(id);
    if (const auto* point = std::get_if<ReferencePoint>(reference)) references.push_back({point->name.empty() ? point->id : point->name, point->position});
    else {
      const std::vector<PositioningDistance> more = distancesToTemplate(printout.ends, std::get<StripTemplateEntity>(*reference), context);
      toTemplates.insert(toTemplates.end(), more.begin(), more.end());
    }
  }
  printout.distances = positioningDistances(printout.ends, references);
  printout.distances.insert(printout.distances.end(), toTemplates.begin(), toTemplates.end());

  const TemplateFiles files = templateFiles(product);
  const PrintoutSheets sheets = writeTemplatePrintout(pattern, printout, context.outputFolder / files.pdf, context.outputFolder / files.svg);
  writeMesh(context.outputFolder / files.stl, mesh);

  ReportJson positioning = ReportJson::array();
  for (const PositioningDistance& distance : printout.distances)
    positioning.push_back({{"end", distance.end}, {"reference", distance.reference}, {"distance_mm", rounded(distance.distanceMm, 0.01)}});
  return {{"template", entity.id},
          {"segment", segmentEntity.id},
          {"svg", files.svg},
          {"stl", files.stl},
          {"outer_surface", {{"faces", outer.faces.size()}, {"area_mm2", rounded(outer.area, 0.01)}}},
          {"main_plane", {{"point", roundedPoint(strips.mainPlane.point)}, {"normal", roundedPoint(strips.mainPlane.normal, 1e-6)},
                          {"rms_of_points_mm", rounded(strips.mainPlaneRmsMm)}}},
          {"strip_width_mm", strips.stripWidthMm},
          {"strip_count", strips.strips.size()},
          {"strips", stripsJson},
          {"max_flat_length_error_mm", rounded(longestFlatError, 1e-6)},
          {"template_mesh", {{"triangles", mesh.F.rows()}, {"max_distance_to_bone_mm", rounded(farthestFromBone, 1e-6)}}},
          {"pattern_mm", {rounded(pattern.bounds.sizes().x(), 0.01), rounded(pattern.bounds.sizes().y(), 0.01)}},
          {"paper", paperSizeName(product.paper)},
          {"sheets", sheets.pages()},
          {"positioning", positioning}};
}

}  // namespace calvaria::detail
