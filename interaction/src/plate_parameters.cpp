#include "calvaria/interaction/plate_parameters.hpp"

#include <algorithm>
#include <cmath>

namespace calvaria::interaction {

const PlateParameterRange& plateParameterRange(PlateParameter parameter) {
  // The thickness as checkPlateOptions allows it (the paper's blanks are 0.2-0.7 mm); screws no
  // closer than 5 mm, perforations than 3 mm, as it refuses.
  static const PlateParameterRange ranges[] = {
      {"overlap (mm)", "overlap", "overlap", "", 0, 2.0, 30.0, 1.0, false, kPlateOverlapMm},
      {"thickness (mm)", "thickness", "thickness", "", 2, 0.1, 3.0, 0.1, false, kPlateThicknessMm},
      {"screw holes every (mm)", "screw_spacing", "screw spacing", "no screw holes", 0, 5.0, 40.0, 1.0, true, 15.0},
      {"perforations every (mm)", "perforation_spacing", "perforation spacing", "no perforations", 0, 3.0, 20.0, 1.0, true, 6.0},
  };
  return ranges[static_cast<int>(parameter)];
}

std::optional<PlateParameter> plateParameterNamed(const std::string& name) {
  for (const PlateParameter parameter : kPlateParameters)
    if (name == plateParameterRange(parameter).name) return parameter;
  return std::nullopt;
}

std::optional<double> plateParameter(const PlateProduct& plate, PlateParameter parameter) {
  switch (parameter) {
    case PlateParameter::Overlap: return plate.overlapMm;
    case PlateParameter::Thickness: return plate.thicknessMm;
    case PlateParameter::ScrewSpacing: return plate.screwSpacingMm;
    case PlateParameter::PerforationSpacing: return plate.perforationSpacingMm;
  }
  return std::nullopt;
}

void setPlateParameter(PlateProduct& plate, PlateParameter parameter, std::optional<double> mm) {
  const PlateParameterRange& range = plateParameterRange(parameter);
  if (!mm && !range.canBeOff) return;
  const std::optional<double> kept = mm ? std::optional(std::clamp(*mm, range.lowest, range.highest)) : std::nullopt;
  switch (parameter) {
    case PlateParameter::Overlap: plate.overlapMm = *kept; break;
    case PlateParameter::Thickness: plate.thicknessMm = *kept; break;
    case PlateParameter::ScrewSpacing:  // proposed along the overlap instead of picked
      plate.screwSpacingMm = kept;
      if (kept) plate.screwPositions.clear();
      break;
    case PlateParameter::PerforationSpacing: plate.perforationSpacingMm = kept; break;
  }
}

std::optional<double> steppedPlateParameter(const PlateProduct& plate, PlateParameter parameter, int steps) {
  const PlateParameterRange& range = plateParameterRange(parameter);
  const std::optional<double> now = plateParameter(plate, parameter);
  if (!now) return steps > 0 ? std::optional(range.whenTurnedOn) : std::nullopt;
  // On the range's grid of steps (a value typed in between lands on it), rounded off float noise.
  const double stepped = std::round((*now + steps * range.step) / range.step) * range.step;
  if (stepped < range.lowest - 1e-9) return range.canBeOff ? std::nullopt : std::optional(range.lowest);
  return std::min(stepped, range.highest);
}

bool plateParameterApplies(const PlateProduct& plate, PlateParameter parameter) {
  return parameter != PlateParameter::Overlap || plate.outline.empty();
}

namespace {
template <typename Plate, typename P>
Plate* firstPlateOver(P& plan, const std::string& design) {
  for (auto& product : plan.products)
    if (Plate* plate = std::get_if<PlateProduct>(&product); plate && (design.empty() || plate->design == design)) return plate;
  return nullptr;
}
}  // namespace

const PlateProduct* plateOver(const Plan& plan, const std::string& design) { return firstPlateOver<const PlateProduct>(plan, design); }
PlateProduct* plateOver(Plan& plan, const std::string& design) { return firstPlateOver<PlateProduct>(plan, design); }

PlateProduct* plateNamed(Plan& plan, const std::string& id) {
  for (Product& product : plan.products)
    if (auto* plate = std::get_if<PlateProduct>(&product); plate && plate->id == id) return plate;
  return nullptr;
}

}  // namespace calvaria::interaction
