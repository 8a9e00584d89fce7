#pragma once
// A plan as a file: read and checked as a whole, written as canonical JSON, saved atomically.

#include <filesystem>
#include <string>

#include "calvaria/planning/plan/plan.hpp"

namespace calvaria {

// Reads and validates a plan. Throws PlanError (unknown field, wrong type, newer version, dangling
// reference, duplicate id) or FileError (cannot read, not JSON).
Plan loadPlan(const std::filesystem::path& file);
Plan parsePlan(const std::string& json, const std::filesystem::path& file);

// The plan as canonical JSON (stable key order, two-space indent, trailing newline).
std::string formatPlan(const Plan& plan);

// Writes the plan atomically: the previous version stays intact until the new one is complete.
void savePlan(const Plan& plan, const std::filesystem::path& file);

}  // namespace calvaria
