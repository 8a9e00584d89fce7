#include "calvaria/interaction/marker_tool.hpp"

#include <fmt/format.h>


namespace calvaria::interaction {
namespace {

std::string kindText(MarkerKind kind, MarkerSide side) { return fmt::format("{} marker ({})", markerKindName(kind), markerSideName(side)); }

}  // namespace

MarkerTool::MarkerTool(MarkerKind kind, MarkerSide side, std::string design) : kind_(kind), side_(side), design_(std::move(design)) {
  status_ = "click the bone to place " + kindText(kind_, side_) + "s; drag one to move it, Ctrl+click to delete";
}

std::string MarkerTool::designOf(const Plan& plan) const {
  for (const Entity& entity : plan.entities)
    if (const auto* design = std::get_if<ImplantDesignEntity>(&entity); design && (design_.empty() || design->id == design_)) return design->id;
  return {};
}

void MarkerTool::handle(const PointerEvent& event, ToolContext& context) {
  if (event.action == PointerAction::Press && (event.buttons & button::kPrimary) != 0) press(event, context);
  else if (event.action == PointerAction::Drag && grabbed_) drag(event, context);
  else if (event.action == PointerAction::Release && grabbed_) {
    // A click on a marker without moving it makes no step.
    if (moved_) {
      context.history.commit();
      status_ = "moved " + grabbed_->marker;
    } else {
      context.history.cancel();
    }
    grabbed_.reset();
  }
}

void MarkerTool::press(const PointerEvent& event, ToolContext& context) {
  const std::optional<PickResult> bone = context.index.pick(event.origin, event.direction, surfaceLayers());
  if (const std::optional<MarkerRef> hit = markerUnderRay(event.origin, event.direction, context)) {
    const MarkerRef ref = *hit;
    if ((event.modifiers & modifier::kControl) != 0) {
      context.history.apply("delete " + ref.marker, [&](Plan& plan) {
        if (ImplantDesignEntity* design = entityNamed<ImplantDesignEntity>(plan, ref.design))
          std::erase_if(design->markers, [&](const ImplantMarker& m) { return m.id == ref.marker; });
      });
      status_ = "deleted " + ref.marker;
      return;
    }
    grabbed_ = ref;
    moved_ = false;
    context.history.begin("move " + ref.marker);
    status_ = "dragging " + ref.marker + " along the bone";
    return;
  }
  if (!bone) {
    status_ = "no bone under the pointer";
    return;
  }
  const std::string design = designOf(context.history.plan());
  if (design.empty()) {
    status_ = "the plan has no implant design to place markers for";
    return;
  }
  std::string id;
  context.history.apply("add " + kindText(kind_, side_), [&](Plan& plan) {
    // Proposed markers recorded into the plan are numbered on their own: skip any id in use.
    const auto taken = [&](const std::string& candidate) {
      if (plan.findEntity(candidate)) return true;
      for (const Entity& entity : plan.entities)
        if (const auto* d = std::get_if<ImplantDesignEntity>(&entity))
          for (const ImplantMarker& m : d->markers)
            if (m.id == candidate) return true;
      return false;
    };
    do id = plan.newEntityId("marker");
    while (taken(id));
    entityNamed<ImplantDesignEntity>(plan, design)->markers.push_back(ImplantMarker{id, kind_, side_, bone->position});
  });
  status_ = fmt::format("added {} ({}) at ({:.1f}, {:.1f}, {:.1f}) mm", id, kindText(kind_, side_), bone->position.x(), bone->position.y(),
                        bone->position.z());
}

void MarkerTool::drag(const PointerEvent& event, ToolContext& context) {
  // Along the surface: the marker goes where the pointer meets the bone, or for a surface marker the
  // template inside the defect (markers themselves are not in the way, they are on another layer).
  const std::optional<PickResult> bone = context.index.pick(event.origin, event.direction, surfaceLayers());
  if (!bone) return;
  const MarkerRef ref = *grabbed_;
  context.history.update([&](Plan& plan) {
    if (ImplantDesignEntity* design = entityNamed<ImplantDesignEntity>(plan, ref.design))
      for (ImplantMarker& marker : design->markers)
        if (marker.id == ref.marker) marker.position = bone->position;
  });
  moved_ = true;
  status_ = fmt::format("{} at ({:.1f}, {:.1f}, {:.1f}) mm", ref.marker, bone->position.x(), bone->position.y(), bone->position.z());
}

void MarkerTool::cancel(ToolContext& context) {
  if (grabbed_) context.history.cancel();
  grabbed_.reset();
  status_ = "marker tool: nothing half done";
}

}  // namespace calvaria::interaction
