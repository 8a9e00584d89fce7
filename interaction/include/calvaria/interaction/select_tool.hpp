#pragma once
// Selects what a click meets: a marker (its ball is met before the bone around it), a bone segment
// or an uncut bone, with the point clicked on it; a click on nothing clears the selection. The
// panel shows the selection's properties, the move tool puts its gizmo there, and the editing
// session draws it highlighted. Selecting changes nothing in the plan.

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

// What a click along this ray selects (an empty Selection when it meets nothing).
Selection selectionUnderRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const ToolContext& context);

// One line naming a selection: "bone-segment-2", "marker-7 of implant-design-1", "bone".
std::string selectionText(const Selection& selection);

class SelectTool : public Tool {
 public:
  SelectTool();
  std::string_view name() const override { return "select"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;  // clears the selection
  bool takesObjects() const override { return true; }
};

}  // namespace calvaria::interaction
