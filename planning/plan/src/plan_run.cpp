#include "calvaria/planning/plan/plan_run.hpp"

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/dicom_series.hpp"
#include "calvaria/planning/io/sha256.hpp"
#include "products/product_makers.hpp"

namespace calvaria {

namespace detail {

ReportJson statisticsJson(const MeshStatistics& s) {
  return {{"vertices", s.vertices},
          {"triangles", s.faces},
          {"components", s.components},
          {"watertight", s.watertight},
          {"boundary_edges", s.boundaryEdges},
          {"boundary_loops", s.boundaryLoops},
          {"non_manifold_edges", s.nonManifoldEdges},
          {"inconsistent_edges", s.inconsistentEdges},
          {"degenerate_faces", s.degenerateFaces},
          {"bounding_box_mm",
           {{"min", {s.bounds.min.x(), s.bounds.min.y(), s.bounds.min.z()}},
            {"max", {s.bounds.max.x(), s.bounds.max.y(), s.bounds.max.z()}}}},
          {"area_mm2", s.area},
          {"volume_mm3", s.volume}};
}

const TriMesh& sourceMesh(const std::string& id, const ProductContext& context) {
  return *context.evaluation.mesh(context.plan, id);  // the evaluation keeps it
}

}  // namespace detail

VolumeReadOptions volumeReadOptions(const PlanInput& input) {
  VolumeReadOptions options;
  options.seriesUid = input.series;
  options.segment = input.segment;
  return options;
}

std::string inputSha256(const PlanInput& input, const std::filesystem::path& resolved) {
  if (input.kind == InputKind::Volume && isDicomPath(resolved))
    return sha256OfVolume(readVolume(resolved, volumeReadOptions(input)));
  return sha256OfFile(resolved);
}

std::vector<InputCheck> checkInputs(const Plan& plan, const std::filesystem::path& planFile) {
  std::vector<InputCheck> checks;
  for (const PlanInput& input : plan.inputs) {
    InputCheck check;
    check.id = input.id;
    check.path = resolveInputPath(planFile, input);
    check.sha256 = inputSha256(input, check.path);
    if (!input.sha256) check.status = InputCheck::Status::Unrecorded;
    else if (*input.sha256 != check.sha256) check.status = InputCheck::Status::Changed;
    checks.push_back(std::move(check));
  }
  return checks;
}

RunResult runPlan(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& outputFolder,
                  const RunOptions& options) {
  // Inputs first: a changed input is reported before anything is regenerated.
  const std::vector<InputCheck> checks = checkInputs(plan, planFile);
  detail::ReportJson inputs = detail::ReportJson::array();
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const InputCheck& check = checks[i];
    const PlanInput& input = plan.inputs[i];
    std::string status = "verified";
    if (check.status == InputCheck::Status::Changed) {
      status = "changed";
      const std::string message = "input '" + check.id + "' (" + check.path.string() +
                                  ") changed since the plan recorded it: sha256 is " + check.sha256.substr(0, 12) +
                                  "…, the plan has " + input.sha256->substr(0, 12) + "…";
      if (!options.acceptChangedInputs)
        throw Error(message + "; check the file, then rerun with --accept-changed-inputs");
      if (options.warn) options.warn(message);
    } else if (check.status == InputCheck::Status::Unrecorded) {
      status = "unrecorded";
      if (options.warn) options.warn("input '" + check.id + "' has no sha256 in the plan; its content is not verified");
    }
    inputs.push_back({{"id", check.id}, {"path", input.path.generic_string()}, {"sha256", check.sha256}, {"status", status}});
  }

  RunResult result;
  PlanEvaluation evaluation(planFile);  // what the products make, for the products that build on them
  detail::ReportJson products = detail::ReportJson::array();
  for (const Product& product : plan.products) {
    const std::string id = productId(product);
    detail::ProductContext context{plan, planFile, outputFolder, [&](double f) {
                                     if (options.progress) options.progress(id, f);
                                   },
                                   evaluation};
    detail::ReportJson entry;
    entry["id"] = id;
    entry["type"] = productType(product);
    std::visit(
        [&](const auto& p) {
          entry["file"] = p.file;
          using Type = std::decay_t<decltype(p)>;
          detail::ReportJson figures;
          if constexpr (std::is_same_v<Type, CleanMeshProduct>) figures = detail::makeCleanMesh(p, context);
          else if constexpr (std::is_same_v<Type, MeshFromVolumeProduct>) figures = detail::makeMeshFromVolume(p, context);
          else if constexpr (std::is_same_v<Type, DefectProduct>) figures = detail::makeDefect(p, context);
          else if constexpr (std::is_same_v<Type, ImplantProduct>) figures = detail::makeImplant(p, context);
          else if constexpr (std::is_same_v<Type, OsteotomyProduct>) figures = detail::makeOsteotomy(p, context);
          else if constexpr (std::is_same_v<Type, PlateProduct>) figures = detail::makePlate(p, context);
          else if constexpr (std::is_same_v<Type, DieProduct>) figures = detail::makeDie(p, context);
          else if constexpr (std::is_same_v<Type, OuterSurfaceProduct>) figures = detail::makeOuterSurface(p, context);
          else figures = detail::makeStripTemplate(p, context);
          for (auto& [key, value] : figures.items()) entry[key] = value;
          if constexpr (std::is_same_v<Type, OsteotomyProduct>) {
            entry.erase("file");  // the segments' files are listed with them
            for (const auto& segment : figures["segments"]) result.files.push_back(outputFolder / segment["file"].get<std::string>());
          } else {
            result.files.push_back(outputFolder / p.file);
          }
          if constexpr (std::is_same_v<Type, DefectProduct>) result.files.push_back(outputFolder / p.pieceFile);
          if constexpr (std::is_same_v<Type, StripTemplateProduct>) {
            const TemplateFiles files = templateFiles(p);
            result.files.push_back(outputFolder / files.svg);
            result.files.push_back(outputFolder / files.stl);
          }
          if constexpr (std::is_same_v<Type, PlateProduct>) {
            const PlateFiles files = plateFiles(p);
            result.files.push_back(outputFolder / files.outlineSvg);
            result.files.push_back(outputFolder / files.outlineDxf);
          }
        },
        product);
    if (options.progress) options.progress(id, 1.0);
    products.push_back(std::move(entry));
  }

  detail::ReportJson report;
  report["calvaria_report"] = 1;
  report["plan"] = {{"id", plan.id}, {"title", plan.title}, {"date", plan.date}, {"file", planFile.filename().string()}};
  report["inputs"] = std::move(inputs);
  report["products"] = std::move(products);
  result.report = outputFolder / "report.json";
  writeFileAtomically(result.report, report.dump(2) + "\n");
  result.files.push_back(result.report);
  return result;
}

}  // namespace calvaria
