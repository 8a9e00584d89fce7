#pragma once
// Internal: the whole-plan checks that follow reading its fields (plan_references.cpp), and the
// path of a list element in their messages.

#include <cstddef>
#include <filesystem>
#include <string>

#include "calvaria/planning/plan/plan.hpp"

namespace calvaria {

// Throws PlanError naming the field: an empty or repeated id, a reference to nothing or to the wrong
// kind of thing, a product that uses a mesh made after it, an output file written twice.
void checkPlanReferences(const Plan& plan, const std::filesystem::path& file);

inline std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

}  // namespace calvaria
