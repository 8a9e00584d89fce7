#pragma once
// The figures of a cranioplasty plate and of its die as the JSON objects that `calvaria plate` and
// `calvaria die` write with --report and `calvaria run` puts in its report: one spelling for both.

#include <nlohmann/json.hpp>
#include <string>

#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"

namespace calvaria {

nlohmann::ordered_json plateReportObject(const CranioplastyPlate& plate, const PlateOptions& options);
nlohmann::ordered_json dieReportObject(const HydroformingDie& die, const DieOptions& options);

}  // namespace calvaria
