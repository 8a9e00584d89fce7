#pragma once
// The parameters of a plan's plate product that the viewer's panel and the headset's menu edit (the
// plate paper, 2.2.2): each with the range a slider or a step button keeps it in. Screw holes and
// perforations can be off; the overlap is set by the outline when the plate has one.

#include <optional>
#include <string>

#include "calvaria/planning/plan/plan.hpp"

namespace calvaria::interaction {

enum class PlateParameter { Overlap, Thickness, ScrewSpacing, PerforationSpacing };
inline constexpr PlateParameter kPlateParameters[] = {PlateParameter::Overlap, PlateParameter::Thickness, PlateParameter::ScrewSpacing,
                                                      PlateParameter::PerforationSpacing};

struct PlateParameterRange {
  const char* label;     // "overlap (mm)", beside a slider
  const char* name;      // "screw_spacing", as scripts say it
  const char* words;     // "screw spacing", as undo steps and messages say it
  const char* offWords;  // "no screw holes" (empty for one that cannot be off)
  int decimals;          // shown with its unit
  double lowest, highest, step;
  bool canBeOff;        // screw holes and perforations
  double whenTurnedOn;  // the value a parameter that was off takes
};
const PlateParameterRange& plateParameterRange(PlateParameter parameter);
// The parameter of that name ("overlap", "thickness", "screw_spacing", "perforation_spacing").
std::optional<PlateParameter> plateParameterNamed(const std::string& name);

// The value in mm; nullopt where it is off.
std::optional<double> plateParameter(const PlateProduct& plate, PlateParameter parameter);
// Sets it, kept within its range; nullopt turns off one that can be off (and is ignored otherwise).
void setPlateParameter(PlateProduct& plate, PlateParameter parameter, std::optional<double> mm);
// The value `steps` of the range's steps on from the present one: from off, the value it takes when
// turned on; below the lowest, off for one that can be off.
std::optional<double> steppedPlateParameter(const PlateProduct& plate, PlateParameter parameter, int steps);
// The overlap is the outline's where the plate has one: the slider has nothing to set.
bool plateParameterApplies(const PlateProduct& plate, PlateParameter parameter);

// The first plate product over implant design `design` (any design when empty); null when none.
const PlateProduct* plateOver(const Plan& plan, const std::string& design = {});
PlateProduct* plateOver(Plan& plan, const std::string& design = {});
PlateProduct* plateNamed(Plan& plan, const std::string& id);

}  // namespace calvaria::interaction
