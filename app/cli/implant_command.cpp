#include <chrono>
#include <cstdio>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/implant/implant_report.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plan/implant_plan.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "commands.hpp"
#include "positive_number.hpp"
#include "point_option.hpp"

namespace calvaria::app {
namespace {

struct ImplantArguments {
  std::string skull, output, report, templateChoice = "auto", centre, plan, designId;
  bool record = false, plainSphere = false;
  double spacing = MarkerProposalOptions{}.spacing;
  double clearance = 0.0;
  double thickness = 0.0;
  double smoothingRadius = MarkerSmoothingOptions{}.radius;
  double borderWeight = MarkerSmoothingOptions{}.borderWeight;
  int iterations = MarkerSmoothingOptions{}.iterations;
};

// The plan's implant_design entity named by --design, or its only one.
ImplantDesignEntity& designEntity(Plan& plan, const std::string& wanted, const std::string& planFile) {
  ImplantDesignEntity* found = nullptr;
  int count = 0;
  for (Entity& entity : plan.entities)
    if (auto* design = std::get_if<ImplantDesignEntity>(&entity)) {
      ++count;
      if (wanted.empty() || design->id == wanted) found = design;
    }
  if (!wanted.empty() && !found) throw Error(planFile + ": no implant_design entity with id '" + wanted + "'");
  if (count == 0) throw Error(planFile + ": the plan has no implant_design entity");
  if (wanted.empty() && count > 1) throw Error(planFile + ": the plan has " + std::to_string(count) + " implant designs; choose one with --design");
  return *found;
}

void runImplant(const ImplantArguments& arguments, const CLI::App& command) {
  meshFormatOf(arguments.output);
  auto given = [&](const char* option) { return command.count(option) > 0; };
  if (arguments.record && arguments.plan.empty()) throw Error("--record needs --plan: it records the design in that plan");
  // The plan's design first; what the command line gives overrides it.
  Plan plan;
  ImplantDesignEntity* entity = nullptr;
  ImplantDesignOptions options;
  if (!arguments.plan.empty()) {
    plan = loadPlan(arguments.plan);
    entity = &designEntity(plan, arguments.designId, arguments.plan);
    options = implantDesignOptions(*entity, plan, arguments.plan);
  }
  if (given("--template")) {
    // A method by name, or else the file of a template mesh.
    const std::optional<ReferenceMethod> named = referenceMethodNamed(arguments.templateChoice);
    if (named && *named != ReferenceMethod::Mesh) {
      options.referenceMethod = *named;
    } else {
      options.referenceMethod = ReferenceMethod::Mesh;
      options.referenceMesh = readMesh(arguments.templateChoice);
    }
  }
  if (arguments.plainSphere) {
    if (options.referenceMethod != ReferenceMethod::Sphere && options.referenceMethod != ReferenceMethod::Automatic)
      throw Error(std::string("--plain-sphere is for the sphere template, but the template is ") + referenceMethodName(options.referenceMethod));
    options.bendSphereToRing = false;
  }
  if (given("--defect-center")) options.defectCentre = parsePoint(arguments.centre, "--defect-center");
  if (given("--spacing")) options.proposal.spacing = arguments.spacing;
  if (given("--clearance")) options.proposal.clearance = arguments.clearance;
  if (given("--thickness")) options.solid.thickness = arguments.thickness;
  if (given("--smoothing-radius")) options.smoothing.radius = arguments.smoothingRadius;
  if (given("--border-weight")) options.smoothing.borderWeight = arguments.borderWeight;
  if (given("--iterations")) options.smoothing.iterations = arguments.iterations;
  // Markers recorded in the plan belong to the plan's defect; new proposal choices make new markers.
  if (given("--spacing") || given("--clearance") || given("--thickness") || given("--defect-center") || given("--template") ||
      arguments.plainSphere)
    options.markers.reset();

  const TriMesh skull = readMesh(arguments.skull);
  const auto start = std::chrono::steady_clock::now();
  const ImplantDesign design = designImplant(skull, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeMesh(arguments.output, design.solid.mesh);
  if (!arguments.report.empty()) writeImplantReport(arguments.report, design, arguments.output);
  if (arguments.record) {
    // The sphere the markers were placed on, so that the plan checks them against it when run again.
    if (arguments.plainSphere) entity->plainSphere = true;
    recordDesign(*entity, design, plan);
    savePlan(plan, arguments.plan);
    std::printf("recorded         the defect centre and %zu markers in %s (design %s)\n", entity->markers.size(), arguments.plan.c_str(),
                entity->id.c_str());
  }

  const Eigen::Vector3d& c = design.patch.centre;
  if (design.found)
    std::printf("defect           found by %s evidence near (%.1f, %.1f, %.1f)\n", design.found->evidence.c_str(),
                design.found->centre.x(), design.found->centre.y(), design.found->centre.z());
  if (!design.foundAlso.empty())
    std::printf("also seen        %s (--defect-center picks one)\n", describeCandidates(design.foundAlso).c_str());
  std::printf("defect centre    (%.1f, %.1f, %.1f), axis (%.3f, %.3f, %.3f), border radius up to %.1f mm\n", c.x(), c.y(), c.z(),
              design.patch.axis.x(), design.patch.axis.y(), design.patch.axis.z(), design.defectRadius);
  std::printf("template         %s: %s (fit rms %.2f mm)\n", referenceMethodName(design.referenceMethod), design.referenceReason.c_str(),
              design.referenceFitRms);
  if (design.referenceBendAtCentre)
    std::printf("template bend    %+.1f mm at the defect centre, onto the bone next to the defect (--plain-sphere: the fitted sphere alone)\n",
                *design.referenceBendAtCentre);
  std::printf("markers          %zu (smoothing: radius %.1f mm, border weight %.1f, %d iterations)\n", design.markers.size(),
              options.smoothing.radius, options.smoothing.borderWeight, options.smoothing.iterations);
  std::printf("implant          %s: %lld triangles, %.0f mm³, outer area %.0f mm², thickness %.2f-%.2f mm\n", arguments.output.c_str(),
              static_cast<long long>(design.solid.mesh.F.rows()), design.solid.volume, design.solid.outerArea, design.solid.thicknessMin,
              design.solid.thicknessMax);
  std::printf("border fit       implant border to skull: mean %.2f mm, max %.2f mm\n", design.borderDistanceMean, design.borderDistanceMax);
  std::printf("side wall        %s; gap to the defect's wall: mean %.2f mm, max %.2f mm\n", design.insidePlacement.c_str(),
              design.sideWallGapMean, design.sideWallGapMax);
  if (design.predictedBoneVolume > 0.0)
    std::printf("confidence       %.0f%% of the border open; volume %.2f of the %.0f mm³ the template predicts\n",
                100.0 * design.openBorderFraction, design.solid.volume / design.predictedBoneVolume, design.predictedBoneVolume);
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
      "checked implant. Options given here override the plan's design. Examples:\n"
      "  calvaria implant defective.stl --out implant.stl --report implant.json\n"
      "  calvaria implant defective.stl --out implant.stl --plan case.plan.json --record");
  static ImplantArguments arguments;
  command->add_option("SKULL", arguments.skull, "skull mesh with the defect (.stl, .obj, .ply)")->required();
  command->add_option("--out", arguments.output, "the implant (.stl, .obj, .ply)")->required();
  command->add_option("--report", arguments.report, "also write the design figures as JSON");
  command->add_option("--template", arguments.templateChoice, "auto (default), mirror, sphere, or a template mesh file");
  command->add_flag("--plain-sphere", arguments.plainSphere,
                    "with the sphere template: the sphere fitted to the bone around the defect alone, not bent onto the bone\n"
                    "next to it (for a large defect whose middle bulges more than its border says)");
  command->add_option("--defect-center", arguments.centre, "defect centre X,Y,Z in mm (LPS); found automatically without it");
  command->add_option("--spacing", arguments.spacing, "mm between proposed markers (default 3)")->check(kPositiveNumber);
  command->add_option("--clearance", arguments.clearance, "mm gap between implant and defect border (default 0)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--thickness", arguments.thickness,
                      "make the implant this thick (mm) instead of following the bone's thickness")
      ->check(kPositiveNumber);
  command->add_option("--smoothing-radius", arguments.smoothingRadius, "Laplacian smoothing radius x in mm (default 6)");
  command->add_option("--border-weight", arguments.borderWeight, "weight y of the edge markers in smoothing (default 2)");
  command->add_option("--iterations", arguments.iterations, "smoothing iterations, 0 for none (default 2)");
  command->add_option("--plan", arguments.plan, "take the design (centre, template, markers, parameters) from this plan's implant_design");
  command->add_option("--design", arguments.designId, "which implant_design of the plan (needed when it has several)");
  command->add_flag("--record", arguments.record, "write the defect centre and the placed markers into the plan (atomically)");
  command->callback([command] { runImplant(arguments, *command); });
}

}  // namespace calvaria::app
