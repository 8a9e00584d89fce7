#include <spdlog/spdlog.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "asset_location.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/slice_scene.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_run.hpp"
#include "commands.hpp"
#include "picture.hpp"
#include "slice_picture.hpp"
#include "terminal_progress.hpp"

namespace calvaria::app {
namespace {

void runAndReport(const std::filesystem::path& planFile, const std::filesystem::path& output, bool acceptChanged) {
  const auto start = std::chrono::steady_clock::now();
  const Plan plan = loadPlan(planFile);
  TerminalProgress progress("run");
  RunOptions options;
  options.acceptChangedInputs = acceptChanged;
  options.progress = [&](const std::string& product, double f) { progress.update(f, product); };
  options.warn = [&](const std::string& message) {
    progress.finish();
    spdlog::warn("{}", message);
  };
  const RunResult result = runPlan(plan, planFile, output, options);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("plan %s (%s): %zu products in %.2f s\n", plan.id.c_str(), plan.title.c_str(), plan.products.size(),
              seconds);
  for (const auto& file : result.files) std::printf("  %s\n", file.string().c_str());
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto* command = app.add_subcommand("run", "Regenerate every product of a plan into a folder");
  command->footer(
      "Reads the plan, checks each input file against the SHA-256 the plan recorded (a changed input stops\n"
      "the run before anything is written), then makes every product the plan names and writes report.json\n"
      "with the parameters used and the figures measured. The same plan gives byte-identical files.\n"
      "The plan format is described in docs/plan-format.md.");
  static std::string plan, output;
  static bool acceptChanged = false;
  command->add_option("PLAN", plan, "plan file (.json)")->required();
  command->add_option("--out", output, "folder for the products (created if missing)")->required();
  command->add_flag("--accept-changed-inputs", acceptChanged, "run even if an input differs from the plan's record");
  command->callback([] { runAndReport(plan, output, acceptChanged); });
}

void addDemoCommand(CLI::App& app) {
  auto* command = app.add_subcommand("demo", "Run the bundled demo plan on the bundled skull data");
  command->footer(
      "Runs assets/plans/demo.plan.json, draws the skull with its defect and the implant from the left, from\n"
      "above and from the front into pictures/ beside the products, the cranioplasty plate over the same\n"
      "defect from the left and its section on the coronal slice through the defect, and the plate's\n"
      "hydroforming die; then runs assets/plans/osteotomy.plan.json\n"
      "(the skull cut by two planes, its frontal bone advanced) into osteotomy/ and draws it from the left; then\n"
      "assets/plans/templates.plan.json (frontal and occipital bone moved, a strip cutting template for each, as\n"
      "1:1 PDF, SVG and STL) into templates/, drawn before and after the segments are moved.");
  static std::string output = "calvaria-demo";
  command->add_option("--out", output, "folder for the products (default ./calvaria-demo)");
  command->callback([] {
    const std::filesystem::path planFile = assetFolder() / "plans" / "demo.plan.json";
    runAndReport(planFile, output, false);
    const render::Scene scene = interaction::planScene(loadPlan(planFile), planFile, output);
    // The implant and the plate are two ways to close the same defect: each drawn on the skull alone.
    const auto without = [&](const std::string& name) {
      render::Scene part = scene;
      std::erase_if(part.meshes, [&](const render::SceneMesh& mesh) { return mesh.name == name; });
      return part;
    };
    PictureWriter pictures;
    const auto draw = [&](const render::Scene& drawn, render::AnatomicalView view, const std::string& stem) {
      const std::filesystem::path picture = std::filesystem::path(output) / "pictures" / (stem + "_" + std::string(render::anatomicalViewName(view)) + ".png");
      PictureOptions options;
      options.view = view;
      pictures.write(drawn, options, picture);
      std::printf("  %s\n", picture.string().c_str());
    };
    for (const auto view : {render::AnatomicalView::Left, render::AnatomicalView::Superior, render::AnatomicalView::Anterior})
      draw(without("plate.stl"), view, "implant");
    draw(without("implant.stl"), render::AnatomicalView::Left, "plate");
    // The plate's and the implant's sections on the coronal slice of the plan's volume (the
    // segmentation the skull was meshed from, its bone still there) through the defect's centre.
    {
      const Plan demo = loadPlan(planFile);
      const auto defect = std::find_if(demo.products.begin(), demo.products.end(), [](const Product& p) { return std::holds_alternative<DefectProduct>(p); });
      const std::vector<std::string> inputs{planFile.string()};
      const Volume volume = sliceVolume(inputs, "");
      const double y = defect == demo.products.end() ? 0.0 : std::get<DefectProduct>(*defect).centre.y();
      const SlicePlane plane = parseSlice(fmt::format("coronal:{}", y), volume, inputs);
      const std::filesystem::path picture = std::filesystem::path(output) / "pictures" / "plate_coronal.png";
      pictures.write(sliceScene(scene, volume, plane, parseWindow("", volume)), interaction::sliceCamera(plane, 4.0f / 3.0f), 1200, 900, picture);
      std::printf("  %s\n", picture.string().c_str());
    }
    // The die on its own, the plate on it.
    render::Scene die;
    die.meshes.push_back(interaction::meshFileObject(std::filesystem::path(output) / "die.stl", interaction::kBoneColour));
    die.meshes.push_back(interaction::meshFileObject(std::filesystem::path(output) / "plate.stl", interaction::kPlateColour));
    draw(die, render::AnatomicalView::Left, "die");
    const std::filesystem::path osteotomyPlan = assetFolder() / "plans" / "osteotomy.plan.json";
    const std::filesystem::path osteotomyFolder = std::filesystem::path(output) / "osteotomy";
    runAndReport(osteotomyPlan, osteotomyFolder.string(), false);
    PictureOptions left;
    left.view = render::AnatomicalView::Left;
    const std::filesystem::path picture = std::filesystem::path(output) / "pictures" / "osteotomy_left.png";
    pictures.write(interaction::planScene(loadPlan(osteotomyPlan), osteotomyPlan, osteotomyFolder), left, picture);
    std::printf("  %s\n", picture.string().c_str());
    const std::filesystem::path templatePlan = assetFolder() / "plans" / "templates.plan.json";
    const std::filesystem::path templateFolder = std::filesystem::path(output) / "templates";
    runAndReport(templatePlan, templateFolder.string(), false);
    const Plan templates = loadPlan(templatePlan);
    for (const auto& [placement, name] : {std::pair{interaction::SegmentPlacement::AsCut, "as_cut"}, std::pair{interaction::SegmentPlacement::Planned, "planned"}})
      for (const auto view : {render::AnatomicalView::Anterior, render::AnatomicalView::Left}) {
        PictureOptions options;
        options.view = view;
        const std::filesystem::path drawn =
            std::filesystem::path(output) / "pictures" / ("templates_" + std::string(name) + "_" + std::string(render::anatomicalViewName(view)) + ".png");
        pictures.write(interaction::planScene(templates, templatePlan, templateFolder, placement), options, drawn);
        std::printf("  %s\n", drawn.string().c_str());
      }
    std::printf("demo products are in %s (see report.json there)\n", std::filesystem::absolute(output).string().c_str());
  });
}

}  // namespace calvaria::app
