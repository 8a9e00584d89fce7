#pragma once
// Internal: the cut report as a JSON object, for an osteotomy's entry in a plan run's report.json.

#include <nlohmann/json.hpp>

#include "calvaria/planning/cutting/cut_report.hpp"

namespace calvaria::detail {

nlohmann::ordered_json cutReportObject(const CutReportInputs& inputs, const BoneCut& cut);

}  // namespace calvaria::detail
