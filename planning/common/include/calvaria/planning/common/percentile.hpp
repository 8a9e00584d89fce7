#pragma once
// Internal: order statistics of a list of figures (distances, thicknesses), in linear time.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace calvaria::detail {

// The value below which `fraction` of the values lie (the element at index ⌊fraction·n⌋ when
// sorted); 0 for an empty list. Takes a copy, since it reorders.
inline double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::min<double>(static_cast<double>(values.size()) - 1.0, fraction * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

inline double median(std::vector<double> values) { return percentile(std::move(values), 0.5); }

}  // namespace calvaria::detail
