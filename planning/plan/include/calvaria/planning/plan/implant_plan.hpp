#pragma once
// A plan's implant_design entity as designImplant's options, and the designed markers back into the
// entity, so that the tools that move or delete markers edit the plan and keep their ids.

#include <filesystem>

#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/plan/plan.hpp"

namespace calvaria {

// What the entity leaves out keeps the planning core's default. A "mesh" reference is read from the
// plan's input (relative to the plan file). Throws Error or FileError naming the entity.
ImplantDesignOptions implantDesignOptions(const ImplantDesignEntity& entity, const Plan& plan, const std::filesystem::path& planFile);

// Stores the design's placed markers in the entity with fresh plan ids ("marker-<n>"), and the defect
// centre and symmetry plane it used, so that running the plan again reproduces the design without
// a search.
void recordDesign(ImplantDesignEntity& entity, const ImplantDesign& design, Plan& plan);

}  // namespace calvaria
