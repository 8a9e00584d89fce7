#include "calvaria/planning/compare/comparison_report.hpp"

#include <fmt/format.h>

#include "calvaria/planning/common/report_numbers.hpp"
#include "calvaria/planning/io/file_io.hpp"

namespace calvaria {
namespace {

nlohmann::ordered_json summaryObject(const DeviationSummary& s, bool withMin) {
  using detail::rounded;
  nlohmann::ordered_json o;
  // + 0.0 turns a rounded -0 into 0.
  if (withMin) o["min"] = rounded(s.min) + 0.0;
  o["max"] = rounded(s.max) + 0.0;
  o["mean"] = rounded(s.mean) + 0.0;
  o["sd"] = rounded(s.sd);
  o["rms"] = rounded(s.rms);
  o["p50"] = rounded(s.p50) + 0.0;
  o["p90"] = rounded(s.p90) + 0.0;
  o["p95"] = rounded(s.p95) + 0.0;
  o["p99"] = rounded(s.p99) + 0.0;
  return o;
}

}  // namespace

nlohmann::json transformJson(const RigidMotion& motion) {
  nlohmann::json transform = nlohmann::json::array();
  const Eigen::Matrix4d m = motion.matrix();
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) transform.push_back(detail::rounded(m(r, k), 1e-9));
  return transform;
}

std::string millimetres(double value) { return fmt::format("{:.3f}", value); }

nlohmann::ordered_json comparisonReportObject(const SurfaceComparison& c, const ComparisonOptions& options) {
  using detail::rounded;
  nlohmann::ordered_json report;
  nlohmann::ordered_json& alignment = report["alignment"];
  alignment["method"] = alignmentMethodName(c.method);
  alignment["transform"] = transformJson(c.motion);
  alignment["rms_mm"] = rounded(c.alignmentRmsMm);
  alignment["rotation_degrees"] = rounded(c.motion.angleDegrees());
  alignment["translation_mm"] = rounded(c.motion.translation.norm());
  if (c.method != AlignmentMethod::None) {
    alignment["iterations"] = c.iterations;
    alignment["trimmed_share"] = options.icp.trimmedShare;
  }
  if (c.landmarkRmsMm) alignment["landmark_rms_mm"] = rounded(*c.landmarkRmsMm);

  nlohmann::ordered_json& points = report["points"];
  points["of_a"] = c.pointsOfA;
  points["thinning_grid_mm"] = options.thinningMm;
  points["after_thinning"] = c.pointsAfterThinning;
  points["compared"] = c.statistics.count;

  nlohmann::ordered_json& deviation = report["deviation"];
  deviation["signed"] = summaryObject(c.statistics.signedMm, true);
  deviation["unsigned"] = summaryObject(c.statistics.unsignedMm, false);
  deviation["share_within"] = {{"0.5_mm", rounded(c.statistics.shareWithin05, 1e-4)},
                               {"1_mm", rounded(c.statistics.shareWithin1, 1e-4)},
                               {"2_mm", rounded(c.statistics.shareWithin2, 1e-4)}};

  nlohmann::ordered_json& histogram = report["histogram"];
  histogram["low_mm"] = rounded(c.histogram.lowMm, 1e-6);
  histogram["bin_mm"] = rounded(c.histogram.binMm, 1e-6);
  histogram["counts"] = c.histogram.counts;
  return report;
}

void writeDeviationCsv(const std::filesystem::path& file, const SurfaceComparison& c) {
  std::string csv = "x,y,z,x_on_b,y_on_b,z_on_b,signed_mm,unsigned_mm\n";
  csv.reserve(csv.size() + 80 * c.signedMm.size());
  for (Eigen::Index i = 0; i < c.points.rows(); ++i) {
    const Eigen::Vector3d p = c.points.row(i).transpose(), q = c.motion.apply(p);
    const double d = c.signedMm[static_cast<std::size_t>(i)];
    fmt::format_to(std::back_inserter(csv), "{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), d,
                   std::abs(d));
  }
  writeFileAtomically(file, csv);
}

void writeHistogramCsv(const std::filesystem::path& file, const DeviationHistogram& histogram) {
  std::size_t total = 0;
  for (std::size_t count : histogram.counts) total += count;
  std::string csv = "low_mm,high_mm,count,share\n";
  for (std::size_t i = 0; i < histogram.counts.size(); ++i) {
    const double low = histogram.lowMm + histogram.binMm * double(i);
    fmt::format_to(std::back_inserter(csv), "{:.4f},{:.4f},{},{:.6f}\n", low, low + histogram.binMm, histogram.counts[i],
                   total ? double(histogram.counts[i]) / double(total) : 0.0);
  }
  writeFileAtomically(file, csv);
}

}  // namespace calvaria
