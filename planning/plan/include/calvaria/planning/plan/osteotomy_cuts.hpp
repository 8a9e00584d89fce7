#pragma once
// What an osteotomy product of a plan cuts with: its cutting planes and cut paths, looked up by id,
// and the saw's kerf. The plan run and the editing session both cut from this.

#include <vector>

#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/plan/plan.hpp"

namespace calvaria {

struct OsteotomyCuts {
  std::vector<Plane> planes;
  std::vector<CutPath> paths;
  BoneCutOptions options;

  bool operator==(const OsteotomyCuts&) const = default;
};

// Ids that name no entity of the right type are skipped (a loaded plan has none; a plan being
// edited may, for a moment).
OsteotomyCuts osteotomyCuts(const OsteotomyProduct& product, const Plan& plan);

}  // namespace calvaria
