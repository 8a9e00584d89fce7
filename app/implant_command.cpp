#include <chrono>
#include <cstdio>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/implant_design.hpp"
#include "calvaria/planning/implant_report.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "commands.hpp"
#include "point_option.hpp"

namespace calvaria::app {
namespace {

struct ImplantArguments {
  std::string skull, output, report, templateChoice = "auto", centre;
  double spacing = MarkerProposalOptions{}.spacing;
  double clearance = 0.0;
  double thickness = 0.0;
  double smoothingRadius = MarkerSmoothingOptions{}.radius;
  double borderWeight = MarkerSmoothingOptions{}.borderWeight;
  int iterations = MarkerSmoothingOptions{}.iterations;
};

void runImplant(const ImplantArguments& arguments) {
  meshFormatOf(arguments.output);
  ImplantDesignOptions options;
  if (arguments.templateChoice == "auto")
    options.templateMethod = TemplateMethod::Automatic;
  else if (arguments.templateChoice == "mirror")
    options.templateMethod = TemplateMethod::Mirror;
  else if (arguments.templateChoice == "sphere")
    options.templateMethod = TemplateMethod::Sphere;
  else {
    options.templateMethod = TemplateMethod::Mesh;
    options.templateMesh = readMesh(arguments.templateChoice);
  }
  if (!arguments.centre.empty()) options.defectCentre = parsePoint(arguments.centre, "--defect-center");
  options.proposal.spacing = arguments.spacing;
  options.proposal.clearance = arguments.clearance;
  if (arguments.thickness > 0.0) options.solid.thickness = arguments.thickness;
  options.smoothing.radius = arguments.smoothingRadius;
  options.smoothing.borderWeight = arguments.borderWeight;
  options.smoothing.iterations = arguments.iterations;

  const TriMesh skull = readMesh(arguments.skull);
  const auto start = std::chrono::steady_clock::now();
  const ImplantDesign design = designImplant(skull, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeMesh(arguments.output, design.solid.mesh);
  if (!arguments.report.empty()) writeImplantReport(arguments.report, design, arguments.output);

  const Eigen::Vector3d& c = design.patch.centre;
  if (design.found)
    std::printf("defect           found by %s evidence near (%.1f, %.1f, %.1f)\n", design.found->evidence.c_str(),
                design.found->centre.x(), design.found->centre.y(), design.found->centre.z());
  std::printf("defect centre    (%.1f, %.1f, %.1f), axis (%.3f, %.3f, %.3f), border radius up to %.1f mm\n", c.x(), c.y(), c.z(),
              design.patch.axis.x(), design.patch.axis.y(), design.patch.axis.z(), design.defectRadius);
  std::printf("template         %s: %s (fit rms %.2f mm)\n", templateMethodName(design.templateMethod), design.templateReason.c_str(),
              design.templateFitRms);
  std::printf("markers          %zu (smoothing: radius %.1f mm, border weight %.1f, %d iterations)\n", design.markers.size(),
              options.smoothing.radius, options.smoothing.borderWeight, options.smoothing.iterations);
  std::printf("implant          %s: %lld triangles, %.0f mm³, outer area %.0f mm², thickness %.2f-%.2f mm\n", arguments.output.c_str(),
              static_cast<long long>(design.solid.mesh.F.rows()), design.solid.volume, design.solid.outerArea, design.solid.thicknessMin,
              design.solid.thicknessMax);
  std::printf("border fit       implant border to skull: mean %.2f mm, max %.2f mm\n", design.borderDistanceMean, design.borderDistanceMax);
  std::printf("time             %.2f s after loading\n", seconds);
}

}  // namespace

void addImplantCommand(CLI::App& app) {
  auto* command = app.add_subcommand("implant", "Design a cranial implant for the defect in a skull");
  command->footer(
      "Finds the defect (or takes --defect-center), fits a template surface (the mirrored skull for a\n"
      "one-sided defect, a sphere where the defect reaches the mid-sagittal plane, or a mesh you give),\n"
      "places edge and surface markers inside and outside, smooths them (Laplacian, within a radius,\n"
      "edge markers fixed), triangulates both surfaces (constrained Delaunay) and writes the closed,\n"
      "checked implant. Example:\n"
      "  calvaria implant defective.stl --out implant.stl --report implant.json");
  static ImplantArguments arguments;
  command->add_option("SKULL", arguments.skull, "skull mesh with the defect (.stl, .obj, .ply)")->required();
  command->add_option("--out", arguments.output, "the implant (.stl, .obj, .ply)")->required();
  command->add_option("--report", arguments.report, "also write the design figures as JSON");
  command->add_option("--template", arguments.templateChoice, "auto (default), mirror, sphere, or a template mesh file");
  command->add_option("--defect-center", arguments.centre, "defect centre X,Y,Z in mm (LPS); found automatically without it");
  command->add_option("--spacing", arguments.spacing, "mm between proposed markers (default 3)")->check(CLI::PositiveNumber);
  command->add_option("--clearance", arguments.clearance, "mm gap between implant and defect border (default 0)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--thickness", arguments.thickness,
                      "make the implant this thick (mm) instead of following the template's inner table");
  command->add_option("--smoothing-radius", arguments.smoothingRadius, "Laplacian smoothing radius x in mm (default 6)");
  command->add_option("--border-weight", arguments.borderWeight, "weight y of the edge markers in smoothing (default 2)");
  command->add_option("--iterations", arguments.iterations, "smoothing iterations, 0 for none (default 2)");
  command->callback([] { runImplant(arguments); });
}

}  // namespace calvaria::app
