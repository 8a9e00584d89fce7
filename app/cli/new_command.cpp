#include <chrono>
#include <cstdio>
#include <ctime>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_from_scan.hpp"
#include "commands.hpp"

namespace calvaria::app {
namespace {

std::string today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm local{};
  localtime_r(&now, &local);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &local);
  return text;
}

}  // namespace

void addNewCommand(CLI::App& app) {
  auto* command = app.add_subcommand("new", "Start a plan from a patient's CT (a DICOM folder, NIfTI, NRRD) or a segmentation");
  command->footer(
      "The plan takes the scan as its input (hashed; a DICOM folder's series recorded) and the skull surface as\n"
      "its first product: the bone above 300 HU for a CT (--bone for another threshold), the largest piece,\n"
      "simplified to 300,000 triangles. Then `calvaria run` makes it and `calvaria view` opens it. Example:\n"
      "  calvaria new case.plan.json --ct DICOM/ && calvaria view case.plan.json");
  static std::string planFile, scan, series, segment;
  static double bone = 0.0;
  static long long triangles = 300000;
  command->add_option("PLAN", planFile, "the plan file to write (NAME.plan.json); never overwritten")->required();
  command->add_option("--ct", scan, "the scan: a DICOM folder, DICOMDIR or file of the series, .nii, .nii.gz, .nrrd, .seg.nrrd, .mhd, .mha")
      ->required();
  auto* boneOption = command->add_option("--bone", bone, "bone threshold (default: 300 for a CT in HU, 0.5 for a mask)");
  command->add_option("--series", series, "DICOM: the series to plan on (default: the CT with most slices; `calvaria info DIR` lists them)");
  command->add_option("--segment", segment, "3D Slicer .seg.nrrd: the segment holding the skull");
  command->add_option("--triangles", triangles, "the skull surface's triangles (0: keep all)")->check(CLI::NonNegativeNumber);
  command->callback([boneOption] {
    std::error_code ec;
    if (std::filesystem::exists(planFile, ec))
      throw FileError(planFile, "already exists; a new plan never replaces one (choose another name, or remove it)");
    PlanFromScanOptions options;
    options.series = series;
    options.segment = segment;
    if (boneOption->count()) options.boneThreshold = bone;
    options.date = today();
    options.targetTriangles = triangles;
    const PlanFromScan made = planFromScan(planFile, scan, options);
    savePlan(made.plan, planFile);
    std::printf("%s\n  scan             %s (%d x %d x %d voxels of %.3g x %.3g x %.3g mm)\n", planFile.c_str(), scan.c_str(),
                made.size[0], made.size[1], made.size[2], made.spacing.x(), made.spacing.y(), made.spacing.z());
    if (!made.seriesUid.empty()) std::printf("  series           %s\n", made.seriesUid.c_str());
    std::printf("  skull            skull.stl: bone above %g%s, the largest piece\n", made.boneThreshold,
                made.units == VoxelUnits::Hounsfield ? " HU" : "");
    std::printf("  reference points none placed (place them in the viewer: they are the patient's landmarks)\n");
    std::printf("  next             calvaria run %s --out DIR, or calvaria view %s\n", planFile.c_str(), planFile.c_str());
  });
}

}  // namespace calvaria::app
