#pragma once
// Internal: the implant report as a JSON object, for the implant's entry in a plan run's report.json.

#include <nlohmann/json.hpp>

#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/implant/solid_comparison.hpp"

namespace calvaria::detail {

nlohmann::ordered_json implantReportObject(const ImplantDesign& design, const std::string& implantFile);

// The implant measured against the bone a defect removed (`comparedWith` names the defect), in the
// same rounding as the rest of the report.
nlohmann::ordered_json implantAccuracyObject(const std::string& comparedWith, const SurfaceDeviation& deviation, double dice);

}  // namespace calvaria::detail
