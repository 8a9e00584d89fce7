#pragma once
// The figures of a cut as JSON: the planes, paths and kerf, each segment's file, volume and triangle
// count, and how the volume is accounted for (segments + kerf + dropped slivers = the bone cut).
// The same object is an osteotomy's entry in a plan run's report.json.

#include <span>
#include <string>
#include <vector>

#include "calvaria/planning/cutting/bone_cut.hpp"

namespace calvaria {

struct CutReportInputs {
  std::string input;                       // the mesh cut, as the user named it
  std::span<const Plane> planes;
  std::span<const CutPath> paths;
  BoneCutOptions options;
  double inputVolume = 0.0;                // mm³
  std::vector<std::string> segmentFiles;   // one per segment, in the result's order
};

std::string cutReportJson(const CutReportInputs& inputs, const BoneCut& cut);

}  // namespace calvaria
