#include "calvaria/planning/compare/deviation_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "calvaria/planning/common/percentile.hpp"

namespace calvaria {
namespace {

DeviationSummary summaryOf(const std::vector<double>& values) {
  DeviationSummary s;
  if (values.empty()) return s;
  const double n = double(values.size());
  double sum = 0.0, squares = 0.0;
  s.min = values.front();
  s.max = values.front();
  for (double v : values) {
    sum += v;
    squares += v * v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  s.mean = sum / n;
  s.rms = std::sqrt(squares / n);
  double spread = 0.0;
  for (double v : values) spread += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(spread / (n - 1.0)) : 0.0;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double fraction) {
    return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(fraction * n))];
  };
  s.p50 = at(0.50);
  s.p90 = at(0.90);
  s.p95 = at(0.95);
  s.p99 = at(0.99);
  return s;
}

// 1, 2 or 5 times a power of ten, at least `value`.
double niceCeiling(double value) {
  const double power = std::pow(10.0, std::floor(std::log10(value)));
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (step * power >= value * (1.0 - 1e-12)) return step * power;
  return 10.0 * power;
}

}  // namespace

DeviationStatistics deviationStatistics(const std::vector<double>& signedDeviations) {
  DeviationStatistics statistics;
  statistics.count = signedDeviations.size();
  std::vector<double> distances(signedDeviations.size());
  std::transform(signedDeviations.begin(), signedDeviations.end(), distances.begin(), [](double d) { return std::abs(d); });
  statistics.signedMm = summaryOf(signedDeviations);
  statistics.unsignedMm = summaryOf(distances);
  if (!distances.empty()) {
    const auto share = [&](double limit) {
      return double(std::count_if(distances.begin(), distances.end(), [&](double d) { return d <= limit; })) / double(distances.size());
    };
    statistics.shareWithin05 = share(0.5);
    statistics.shareWithin1 = share(1.0);
    statistics.shareWithin2 = share(2.0);
  }
  return statistics;
}

double deviationRangeMm(const std::vector<double>& signedDeviations) {
  if (signedDeviations.empty()) return 0.01;
  const double low = detail::percentile(signedDeviations, 0.01), high = detail::percentile(signedDeviations, 0.99);
  return niceCeiling(std::max({std::abs(low), std::abs(high), 0.01}));
}

DeviationHistogram deviationHistogram(const std::vector<double>& signedDeviations) {
  constexpr int kBins = 40;
  const double range = deviationRangeMm(signedDeviations);
  DeviationHistogram histogram;
  histogram.lowMm = -range;
  histogram.binMm = 2.0 * range / kBins;
  histogram.counts.assign(kBins, 0);
  for (double d : signedDeviations) {
    const auto bin = static_cast<long>(std::floor((d - histogram.lowMm) / histogram.binMm));
    ++histogram.counts[static_cast<std::size_t>(std::clamp<long>(bin, 0, kBins - 1))];
  }
  return histogram;
}

}  // namespace calvaria
