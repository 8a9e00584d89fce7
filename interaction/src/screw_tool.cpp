#include "calvaria/interaction/screw_tool.hpp"

#include <fmt/format.h>

#include "calvaria/interaction/plate_parameters.hpp"

namespace calvaria::interaction {

ScrewTool::ScrewTool() { status_ = "click the bone round the defect to put a screw hole of the plate there; drag one to move it, Ctrl+click to delete"; }

void ScrewTool::handle(const PointerEvent& event, ToolContext& context) {
  if (event.action == PointerAction::Press && (event.buttons & button::kPrimary) != 0) {
    press(event, context);
  } else if (event.action == PointerAction::Drag && grabbed_) {
    const std::optional<PickResult> bone = context.index.pick(event.origin, event.direction, layer::kBone);
    if (!bone) return;
    const std::size_t hole = *grabbed_;
    context.history.update([&](Plan& plan) {
      if (PlateProduct* plate = plateNamed(plan, plate_); plate && hole < plate->screwPositions.size()) plate->screwPositions[hole] = bone->position;
    });
    moved_ = true;
    status_ = fmt::format("screw hole {} at ({:.1f}, {:.1f}, {:.1f}) mm", hole + 1, bone->position.x(), bone->position.y(), bone->position.z());
  } else if (event.action == PointerAction::Release && grabbed_) {
    // A click on a hole without moving it makes no step.
    if (moved_) context.history.commit();
    else context.history.cancel();
    grabbed_.reset();
  }
}

void ScrewTool::press(const PointerEvent& event, ToolContext& context) {
  const PlateProduct* plate = plateOver(context.history.plan());
  if (!plate) {
    status_ = "the plan has no plate to put screw holes in";
    return;
  }
  plate_ = plate->id;
  const std::optional<PickResult> bone = context.index.pick(event.origin, event.direction, layer::kBone);
  if (!bone) {
    status_ = "no bone under the pointer";
    return;
  }
  std::optional<std::size_t> nearest;
  for (std::size_t k = 0; k < plate->screwPositions.size(); ++k) {
    const double distance = (plate->screwPositions[k] - bone->position).norm();
    if (distance < kGrabScrewMm && (!nearest || distance < (plate->screwPositions[*nearest] - bone->position).norm())) nearest = k;
  }
  const std::string id = plate_;
  if (nearest && (event.modifiers & modifier::kControl) != 0) {
    const std::size_t hole = *nearest;
    context.history.apply(fmt::format("delete screw hole {} of {}", hole + 1, id), [&](Plan& plan) {
      if (PlateProduct* edited = plateNamed(plan, id)) edited->screwPositions.erase(edited->screwPositions.begin() + std::ptrdiff_t(hole));
    });
    status_ = fmt::format("deleted screw hole {} of {}", hole + 1, id);
    return;
  }
  if (nearest) {
    grabbed_ = nearest;
    moved_ = false;
    context.history.begin(fmt::format("move screw hole {} of {}", *nearest + 1, id));
    status_ = fmt::format("dragging screw hole {} along the bone", *nearest + 1);
    return;
  }
  const bool replacesSpacing = plate->screwSpacingMm.has_value();
  context.history.apply(fmt::format("add a screw hole to {}", id), [&](Plan& plan) {
    if (PlateProduct* edited = plateNamed(plan, id)) {
      edited->screwSpacingMm.reset();
      edited->screwPositions.push_back(bone->position);
    }
  });
  status_ = fmt::format("screw hole {} of {} at ({:.1f}, {:.1f}, {:.1f}) mm{}", plateOver(context.history.plan())->screwPositions.size(), id,
                        bone->position.x(), bone->position.y(), bone->position.z(),
                        replacesSpacing ? " (the holes proposed along the overlap are gone: the plate has the picked ones)" : "");
}

void ScrewTool::cancel(ToolContext& context) {
  if (grabbed_) context.history.cancel();
  grabbed_.reset();
  status_ = "screw holes: nothing half done";
}

}  // namespace calvaria::interaction
