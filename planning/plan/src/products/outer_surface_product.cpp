// An outer_surface product: the outer table alone from slice contours, with the counts at each step
// and the splines' accuracy in the report.

#include <cctype>

#include "calvaria/planning/ct/outer_bone_surface.hpp"
#include "calvaria/planning/ct/outer_surface_report_object.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "product_makers.hpp"

namespace calvaria::detail {
namespace {

bool keepsQuads(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".obj";
}

}  // namespace

ReportJson makeOuterSurface(const OuterSurfaceProduct& product, const ProductContext& context) {
  OuterBoneSurfaceOptions options;
  options.spline.maximumDeviationMm = product.accuracyMm;
  options.pointsPerSpline = product.pointsPerSpline;
  options.filter.outerPoints = product.outerPoints;
  options.lowestMm = product.lowestMm;
  options.highestMm = product.highestMm;
  options.progress = [&](double f, const char*) {
    if (context.progress) context.progress(0.9 * f);
  };
  const std::string where = "outer_surface '" + product.id + "': ";
  OuterBoneSurface surface;
  const PlanInput* input = context.plan.findInput(product.input);
  try {
    if (input && input->kind == InputKind::Volume) {
      const Volume volume = readVolume(resolveInputPath(context.planFile, *input), volumeReadOptions(*input));
      options.contours.threshold = product.threshold.value_or(defaultBoneThreshold(volume));
      surface = outerBoneSurface(volume, options);
    } else {
      surface = outerBoneSurface(contoursFromMesh(sourceMesh(product.input, context), {Eigen::Vector3d::UnitZ(), product.sliceSpacingMm}), options);
    }
  } catch (const FileError&) {
    throw;
  } catch (const Error& error) {
    throw Error(where + error.what());
  }
  if (keepsQuads(product.file)) writeFileAtomically(context.outputFolder / product.file, formatQuadObj(surface.mesh));
  else writeMesh(context.outputFolder / product.file, surface.mesh.triangulated());
  ReportJson entry;
  if (input && input->kind == InputKind::Volume) entry["threshold"] = options.contours.threshold;
  const ReportJson figures = outerSurfaceReportObject(surface.report, options);
  entry.update(figures);
  context.evaluation.made(product.id, surface.mesh.triangulated());
  return entry;
}

}  // namespace calvaria::detail
