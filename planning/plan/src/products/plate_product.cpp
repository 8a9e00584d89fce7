#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plate/plate_drawing.hpp"
#include "calvaria/planning/plate/plate_report_object.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {

ReportJson makePlate(const PlateProduct& product, const ProductContext& context) {
  const auto& entity = std::get<ImplantDesignEntity>(*context.plan.findEntity(product.design));
  const ImplantDesign& design = *context.evaluation.implant(context.plan, entity);
  if (context.progress) context.progress(0.6);
  const TriMesh& skull = sourceMesh(entity.skull, context);
  const PlateOptions options = plateOptionsOf(product, context.plan);
  const CranioplastyPlate plate = makePlate(skull, design.solid.outerSurface, options);
  writeMesh(context.outputFolder / product.file, plate.solid);
  const PlateFiles files = plateFiles(product);
  const PlateDrawing drawing = plateDrawing(plate);
  writePlateDrawingSvg(drawing, context.plan.id + " " + product.id, context.outputFolder / files.outlineSvg);
  writePlateDrawingDxf(drawing, context.plan.id + " " + product.id, context.outputFolder / files.outlineDxf);
  ReportJson entry;
  entry["design"] = entity.id;
  if (!product.outline.empty()) entry["outline_from"] = product.outline;
  const ReportJson figures = plateReportObject(plate, options);
  for (const auto& [key, value] : figures.items()) entry[key] = value;
  entry["cutting_outline"] = drawingReportObject(drawing, {files.outlineSvg, files.outlineDxf});
  return entry;
}

// From the plate's file as this run wrote it: the die is made from what goes to the press, as
// `calvaria die` makes it.
ReportJson makeDie(const DieProduct& product, const ProductContext& context) {
  const auto& plateProduct = std::get<PlateProduct>(*context.plan.findProduct(product.plate));
  const TriMesh plate = readMesh(context.outputFolder / plateProduct.file);
  const HydroformingDie die = calvaria::makeDie(plate, dieOptionsOf(product));
  writeMesh(context.outputFolder / product.file, die.solid);
  ReportJson entry;
  entry["plate"] = product.plate;
  const ReportJson figures = dieReportObject(die, dieOptionsOf(product));
  for (const auto& [key, value] : figures.items()) entry[key] = value;
  return entry;
}

}  // namespace calvaria::detail
