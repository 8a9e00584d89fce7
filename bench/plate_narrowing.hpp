#pragma once
// The plate benches' retry as a surgeon would: where the overlap runs off the bone, narrowed to 5 mm
// toward that side (a side narrowed already: halved again, down to 2.5 mm), up to three sides.

#include <algorithm>
#include <string>

#include "calvaria/planning/plate/cranioplasty_plate.hpp"

namespace calvaria::bench {

// `narrowed` gets "SIDE MM" for each narrowing, comma separated. Throws the last refusal.
inline CranioplastyPlate plateNarrowedWhereOffBone(const TriMesh& skull, const TriMesh& span, PlateOptions& options, std::string& narrowed) {
  for (;;) {
    try {
      return makePlate(skull, span, options);
    } catch (const PlateOverlapOffBone& offBone) {
      const auto given = std::find_if(options.sideOverlaps.begin(), options.sideOverlaps.end(),
                                      [&](const SideOverlap& side) { return side.side == offBone.side(); });
      if (given != options.sideOverlaps.end() ? given->mm <= 2.5 : options.sideOverlaps.size() == 3) throw;
      const double mm = given != options.sideOverlaps.end() ? (given->mm *= 0.5) : options.sideOverlaps.emplace_back(SideOverlap{offBone.side(), 5.0}).mm;
      narrowed += (narrowed.empty() ? "" : ", ") + std::string(patientSideName(offBone.side())) + " " + std::to_string(mm).substr(0, 3) + " mm";
    }
  }
}

}  // namespace calvaria::bench
