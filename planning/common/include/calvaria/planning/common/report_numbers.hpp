#pragma once
// Internal: how reports write numbers. Millimetre figures to 0.001 mm: finer digits are noise, and
// stable text keeps runs byte-identical. Dividing by the whole number 1/step gives the double
// nearest the decimal, which prints as written.

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <cmath>

namespace calvaria::detail {

inline double rounded(double value, double step = 1e-3) {
  const double scale = std::round(1.0 / step);
  return std::round(value * scale) / scale;
}

inline nlohmann::json roundedPoint(const Eigen::Vector3d& p, double step = 1e-3) {
  return {rounded(p.x(), step), rounded(p.y(), step), rounded(p.z(), step)};
}

}  // namespace calvaria::detail
