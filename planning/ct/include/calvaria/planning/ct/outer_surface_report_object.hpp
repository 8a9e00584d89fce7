#pragma once
// The figures of an outer bone surface as the JSON object that `calvaria outer-surface --report` writes
// and `calvaria run` puts in its report: one spelling for both.

#include <nlohmann/json.hpp>

#include "calvaria/planning/ct/outer_bone_surface.hpp"

namespace calvaria {

nlohmann::ordered_json outerSurfaceReportObject(const OuterBoneSurfaceReport& report, const OuterBoneSurfaceOptions& options);

}  // namespace calvaria
