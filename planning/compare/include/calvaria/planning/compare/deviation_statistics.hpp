#pragma once
// What a deviation analysis reports of a list of closest-point distances (paper 002, table 2: max and
// mean ± sd; figure 7: their histograms), signed and unsigned.

#include <cstddef>
#include <vector>

namespace calvaria {

struct DeviationSummary {
  double min = 0.0, max = 0.0, mean = 0.0, sd = 0.0, rms = 0.0;
  double p50 = 0.0, p90 = 0.0, p95 = 0.0, p99 = 0.0;
};

struct DeviationStatistics {
  std::size_t count = 0;
  DeviationSummary signedMm;    // positive: A outside B
  DeviationSummary unsignedMm;  // the distances
  double shareWithin05 = 0.0, shareWithin1 = 0.0, shareWithin2 = 0.0;  // of the points within ±0.5, 1, 2 mm
};

DeviationStatistics deviationStatistics(const std::vector<double>& signedDeviations);

// Counts of the signed deviations in equal bins over [low, low + bins·width); values beyond fall in
// the end bins, so that no point is lost from the picture.
struct DeviationHistogram {
  double lowMm = 0.0, binMm = 0.0;
  std::vector<std::size_t> counts;
  double highMm() const { return lowMm + binMm * static_cast<double>(counts.size()); }
};

// The range ±R that shows the deviations: R covers the 1st and 99th percentiles, rounded up to 1, 2 or
// 5 times a power of ten (at least 0.01 mm). The colour maps use it too.
double deviationRangeMm(const std::vector<double>& signedDeviations);

// 40 bins over ±deviationRangeMm.
DeviationHistogram deviationHistogram(const std::vector<double>& signedDeviations);

}  // namespace calvaria
