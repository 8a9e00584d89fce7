#include "calvaria/planning/implant/implant_report_object.hpp"
#include "calvaria/planning/implant/solid_comparison.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makeImplant(const ImplantProduct& product, const ProductContext& context) {
  const auto& entity = std::get<ImplantDesignEntity>(*context.plan.findEntity(product.design));
  const ImplantDesign& design = *context.evaluation.implant(context.plan, entity);
  if (context.progress) context.progress(0.9);
  writeMesh(context.outputFolder / product.file, design.solid.mesh);

  ReportJson entry;
  entry["design"] = entity.id;
  const ReportJson figures = implantReportObject(design, product.file);
  for (const auto& [key, value] : figures.items())
    if (key != "file") entry[key] = value;
  if (!product.compareWith.empty()) {
    // Against the bone the defect removed: what a teacher shows, and how the design is validated.
    const TriMesh& piece = context.evaluation.defect(product.compareWith).piece;
    entry["accuracy"] = implantAccuracyObject(product.compareWith,
                                              surfaceDeviation(design.solid.outerSurface, outerFacesAlong(piece, design.patch)),
                                              diceOfSolids(design.solid.mesh, piece, 0.5));
  }
  return entry;
}

}  // namespace calvaria::detail
