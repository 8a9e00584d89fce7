#pragma once
// Internal: the implant report as a JSON object, for the implant's entry in a plan run's report.json.

#include <nlohmann/json.hpp>

#include "calvaria/planning/implant_design.hpp"

namespace calvaria::detail {

nlohmann::ordered_json implantReportObject(const ImplantDesign& design, const std::string& implantFile);

}  // namespace calvaria::detail
