#pragma once
// Picks the screw holes of the plan's plate one by one (on the overlap, where the surgeon will put
// the screws into sound bone): a click on the bone puts a hole there, a press on one drags it along
// the bone, Ctrl+click deletes it; each edit one undo step. A plate whose holes were proposed every
// N mm is given picked holes instead from the first click on (to move the proposed ones, take them
// into the plan first: EditingSession::takeProposedScrews). Whether a hole lies on the overlap, the
// plate preview says (the plate refuses one that does not, naming it).

#include <cstddef>
#include <optional>
#include <string>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

// A press this close (mm) to a picked hole's point on the bone edits that hole.
inline constexpr double kGrabScrewMm = 3.0;

class ScrewTool : public Tool {
 public:
  ScrewTool();
  std::string_view name() const override { return "screw holes"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;
  bool dragging() const { return grabbed_.has_value(); }

 private:
  void press(const PointerEvent& event, ToolContext& context);

  std::string plate_;                   // the plate product being edited
  std::optional<std::size_t> grabbed_;  // the hole dragged
  bool moved_ = false;
};

}  // namespace calvaria::interaction
