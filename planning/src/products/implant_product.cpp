#include "calvaria/planning/implant_plan.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/solid_comparison.hpp"
#include "implant_report_object.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makeImplant(const ImplantProduct& product, const ProductContext& context) {
  const auto& entity = std::get<ImplantDesignEntity>(*context.plan.findEntity(product.design));
  const ImplantDesignOptions options = implantDesignOptions(entity, context.plan, context.planFile);
  const ImplantDesign design = designImplant(sourceMesh(entity.skull, context), options);
  if (context.progress) context.progress(0.9);
  writeMesh(context.outputFolder / product.file, design.solid.mesh);

  ReportJson entry;
  entry["design"] = entity.id;
  const ReportJson figures = implantReportObject(design, product.file);
  for (const auto& [key, value] : figures.items())
    if (key != "file") entry[key] = value;
  if (!product.compareWith.empty()) {
    // Against the bone the defect removed: what a teacher shows, and how the design is validated.
    const TriMesh& piece = context.made.at(product.compareWith + "/piece");
    entry["accuracy"] = implantAccuracyObject(product.compareWith,
                                              surfaceDeviation(design.solid.outerSurface, outerFacesAlong(piece, design.patch)),
                                              diceOfSolids(design.solid.mesh, piece, 0.5));
  }
  return entry;
}

}  // namespace calvaria::detail
