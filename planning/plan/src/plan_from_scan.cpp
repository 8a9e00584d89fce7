#include "calvaria/planning/plan/plan_from_scan.hpp"

#include <cmath>
#include <cstring>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/sha256.hpp"
#include "calvaria/planning/io/dicom_series.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/plan/plan_products.hpp"
#include "calvaria/planning/plan/plan_run.hpp"

namespace calvaria {

namespace fs = std::filesystem;

PlanFromScan planFromScan(const fs::path& planFile, const fs::path& scan, const PlanFromScanOptions& options) {
  PlanFromScan result;
  PlanInput input;
  input.id = "ct";
  input.kind = InputKind::Volume;
  input.segment = options.segment;
  input.series = options.series;
  std::optional<Volume> read;
  if (isDicomPath(scan) && input.series.empty()) {
    // Record the series read, so that a series added to the folder later does not change the plan;
    // read it from the folder already scanned.
    const DicomFolder folder = scanDicomFolder(scan);
    const DicomSeries& series = defaultDicomSeries(folder, scan);
    input.series = series.uid;
    read = readDicomSeries(series);
  }
  const Volume volume = read ? std::move(*read) : readVolume(scan, volumeReadOptions(input));
  if (options.boneThreshold && !std::isfinite(*options.boneThreshold))
    throw Error("--bone: the threshold must be a finite number");
  result.seriesUid = input.series;
  result.units = volume.units;
  result.boneThreshold = options.boneThreshold.value_or(defaultBoneThreshold(volume));
  result.size = volume.size;
  result.spacing = volume.spacing;
  input.sha256 = isDicomPath(scan) ? sha256OfVolume(volume) : sha256OfFile(scan);  // as inputSha256, read once

  // The scan's path as seen from the plan's folder, so that the two can move together.
  const fs::path planFolder = fs::absolute(planFile).parent_path();
  const fs::path relative = fs::weakly_canonical(fs::absolute(scan)).lexically_relative(fs::weakly_canonical(planFolder));
  input.path = relative.empty() ? fs::absolute(scan) : relative;

  Plan& plan = result.plan;
  std::string stem = planFile.filename().string();
  for (const char* suffix : {".plan.json", ".json"})
    if (stem.size() > std::strlen(suffix) && stem.ends_with(suffix)) {
      stem.resize(stem.size() - std::strlen(suffix));
      break;
    }
  plan.id = stem;
  plan.title = "Planned from " + scan.filename().string() + (result.seriesUid.empty() ? "" : ", DICOM series " + result.seriesUid);
  plan.date = options.date;
  plan.inputs.push_back(input);

  MeshFromVolumeProduct skull;
  skull.id = "skull";
  skull.input = input.id;
  skull.file = "skull.stl";
  skull.iso = result.boneThreshold;
  skull.largestComponentOnly = true;
  skull.targetTriangles = options.targetTriangles;
  plan.products.push_back(skull);
  return result;
}

}  // namespace calvaria
