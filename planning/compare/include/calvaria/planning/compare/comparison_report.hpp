#pragma once
// What `calvaria compare` writes of a comparison: report.json (the alignment and the deviations'
// figures), the per-point deviations and the histogram as CSV. All written atomically.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "calvaria/planning/compare/surface_comparison.hpp"

namespace calvaria {

// {"alignment": {"method", "transform" (4×4, row-major, taking A onto B), "rms_mm", ...},
//  "points": {...}, "deviation": {"signed": {...}, "unsigned": {...}, "share_within": {...}},
//  "histogram": {...}}; deviations in mm from A's points to B.
nlohmann::ordered_json comparisonReportObject(const SurfaceComparison& comparison, const ComparisonOptions& options);

// A motion as the reports write it: its 4×4 matrix, row-major, to 1e-9.
nlohmann::json transformJson(const RigidMotion& motion);

// One line per point measured: its place on A, moved onto B, and its signed and unsigned deviation.
void writeDeviationCsv(const std::filesystem::path& file, const SurfaceComparison& comparison);

// One line per bin: its ends (mm), the count and the share of the points.
void writeHistogramCsv(const std::filesystem::path& file, const DeviationHistogram& histogram);

// "0.123" for a figure in mm, as the tables print it.
std::string millimetres(double value);

}  // namespace calvaria
