// The products' names and the files they write.

#include <filesystem>

#include "calvaria/planning/plan/plan.hpp"
#include "calvaria/planning/plan/plan_products.hpp"

namespace calvaria {

std::string segmentFileName(const OsteotomyProduct& product, std::size_t n) {
  const std::filesystem::path file(product.file);
  return file.stem().string() + "_" + std::to_string(n) + file.extension().string();
}

std::vector<std::pair<std::string, std::string>> productOutputFiles(const Product& product) {
  if (const auto* defect = std::get_if<DefectProduct>(&product)) return {{"file", defect->file}, {"piece_file", defect->pieceFile}};
  if (const auto* strips = std::get_if<StripTemplateProduct>(&product)) {
    const TemplateFiles files = templateFiles(*strips);
    return {{"file", files.pdf}, {"file (its SVG)", files.svg}, {"file (its STL)", files.stl}};
  }
  if (const auto* plate = std::get_if<PlateProduct>(&product)) {
    const PlateFiles files = plateFiles(*plate);
    return {{"file", files.solid}, {"file (its outline as SVG)", files.outlineSvg}, {"file (its outline as DXF)", files.outlineDxf}};
  }
  return {{"file", std::visit([](const auto& p) { return p.file; }, product)}};
}

TemplateFiles templateFiles(const StripTemplateProduct& product) {
  const std::string stem = std::filesystem::path(product.file).stem().string();
  return {product.file, stem + ".svg", stem + ".stl"};
}

PlateFiles plateFiles(const PlateProduct& product) {
  const std::string stem = std::filesystem::path(product.file).stem().string();
  return {product.file, stem + "_outline.svg", stem + "_outline.dxf"};
}

PlateOptions plateOptionsOf(const PlateProduct& product) {
  PlateOptions options;
  options.overlapMm = product.overlapMm;
  options.sideOverlaps = product.sideOverlaps;
  options.thicknessMm = product.thicknessMm;
  options.smoothing = product.smoothing;
  options.screwSpacingMm = product.screwSpacingMm;
  options.screwPositions = product.screwPositions;
  options.screwDiameterMm = product.screwDiameterMm;
  options.perforationSpacingMm = product.perforationSpacingMm;
  options.perforationDiameterMm = product.perforationDiameterMm;
  return options;
}

PlateOptions plateOptionsOf(const PlateProduct& product, const Plan& plan) {
  PlateOptions options = plateOptionsOf(product);
  if (!product.outline.empty())
    if (const Entity* path = plan.findEntity(product.outline))
      if (const auto* curve = std::get_if<CutPathEntity>(path)) options.outline = curve->points;
  return options;
}

DieOptions dieOptionsOf(const DieProduct& product) {
  DieOptions options;
  options.extensionMm = product.extensionMm;
  options.trenchWidthMm = product.trenchWidthMm;
  options.trenchDepthMm = product.trenchDepthMm;
  options.collarHeightMm = product.collarHeightMm;
  options.toolRadiusMm = product.toolRadiusMm;
  options.blankDiameterMm = product.blankDiameterMm;
  return options;
}

const std::string& productId(const Product& product) {
  return std::visit([](const auto& p) -> const std::string& { return p.id; }, product);
}
std::string productType(const Product& product) {
  static const char* const names[] = {"clean_mesh", "mesh_from_volume", "defect", "implant", "osteotomy",
                                      "strip_template", "plate", "die", "outer_surface"};
  static_assert(std::variant_size_v<Product> == 9, "name every product type");
  return names[product.index()];
}

}  // namespace calvaria
