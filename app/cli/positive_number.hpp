#pragma once
// A readable check for options that must be above zero: CLI11's PositiveNumber prints the range up to
// the largest double ("not in range 0.000000 to 1797693…").

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace calvaria::app {

inline const CLI::Validator kPositiveNumber(
    [](std::string& input) -> std::string {
      double value = 0.0;
      if (!CLI::detail::lexical_cast(input, value) || !std::isfinite(value) || !(value > 0.0))
        return "must be a number above 0, not " + input;
      return {};
    },
    "POSITIVE");

}  // namespace calvaria::app
