#pragma once
// The message a plan's JSON is refused with, or "no error".

#include <string>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/plan/plan_file.hpp"

namespace calvaria::testing {

inline std::string planErrorOf(const std::string& json) {
  try {
    parsePlan(json, "plan.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace calvaria::testing
