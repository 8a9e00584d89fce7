#pragma once
// The figures of a cranioplasty plate and of its die as the JSON objects that `calvaria plate` and
// `calvaria die` write with --report and `calvaria run` puts in its report: one spelling for both.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"
#include "calvaria/planning/plate/plate_drawing.hpp"

namespace calvaria {

nlohmann::ordered_json plateReportObject(const CranioplastyPlate& plate, const PlateOptions& options);
// The cutting outline's files and the frame that places the drawing on the plate.
nlohmann::ordered_json drawingReportObject(const PlateDrawing& drawing, const std::vector<std::string>& files);
nlohmann::ordered_json dieReportObject(const HydroformingDie& die, const DieOptions& options);

}  // namespace calvaria
