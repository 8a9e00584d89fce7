#pragma once
// A new plan from a patient's scan: the scan as the plan's input (hashed, its series recorded), the
// skull surface as its first product, so that a clinical engineer goes from the archive to the viewer
// in two commands (`calvaria new case.plan.json --ct DICOM/`, then `calvaria view case.plan.json`).

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "calvaria/planning/plan/plan.hpp"
#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

struct PlanFromScanOptions {
  std::string series;                   // DICOM: the series (empty: the CT with the most slices)
  std::string segment;                  // .seg.nrrd: the segment (empty: its only one)
  std::optional<double> boneThreshold;  // absent: the volume's (300 HU for a CT, 0.5 for a mask)
  std::string date;                     // ISO 8601, the plan's date
  long long targetTriangles = 300000;   // the skull surface simplified to this many (0: all)
};

struct PlanFromScan {
  Plan plan;
  std::string seriesUid;    // the DICOM series read ("" for other volumes)
  VoxelUnits units = VoxelUnits::Unknown;
  double boneThreshold = 0.0;
  std::array<int, 3> size{0, 0, 0};
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();
};

// Reads the scan (throws FileError naming it and what is wrong) and builds the plan that `planFile`
// will hold; the scan's path in it is relative to the plan's folder.
PlanFromScan planFromScan(const std::filesystem::path& planFile, const std::filesystem::path& scan,
                          const PlanFromScanOptions& options);

}  // namespace calvaria
