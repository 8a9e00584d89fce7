// An outer_surface product: the outer table alone from slice contours, with the counts at each step
// and the splines' accuracy in the report.

#include <utility>

#include "calvaria/planning/ct/outer_bone_surface.hpp"
#include "calvaria/planning/ct/outer_surface_report_object.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makeOuterSurface(const OuterSurfaceProduct& product, const ProductContext& context) {
  const OuterBoneSurface surface = context.evaluation.outerBoneSurfaceOf(context.plan, product, [&](double f, const char*) {
    if (context.progress) context.progress(0.9 * f);
  });
  TriMesh triangles = surface.mesh.triangulated();
  if (meshFormatOf(product.file) == MeshFormat::Obj) writeFileAtomically(context.outputFolder / product.file, formatQuadObj(surface.mesh));
  else writeMesh(context.outputFolder / product.file, triangles);
  OuterBoneSurfaceOptions options;  // the figures' own settings, as the evaluation made them
  options.filter.outerPoints = product.outerPoints;
  options.pointsPerSpline = product.pointsPerSpline;
  ReportJson entry;
  if (const PlanInput* input = context.plan.findInput(product.input); input && input->kind == InputKind::Volume)
    entry["threshold"] = surface.threshold;
  const ReportJson figures = outerSurfaceReportObject(surface.report, options);
  entry.update(figures);
  context.evaluation.made(product.id, std::move(triangles));
  return entry;
}

}  // namespace calvaria::detail
