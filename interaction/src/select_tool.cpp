#include "calvaria/interaction/select_tool.hpp"

namespace calvaria::interaction {

Selection selectionUnderRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const ToolContext& context) {
  Selection selection;
  if (const std::optional<MarkerRef> marker = markerUnderRay(origin, direction, context)) {
    selection.entity = marker->design;
    selection.marker = marker->marker;
    return selection;
  }
  const std::optional<PickResult> bone = context.index.pick(origin, direction, layer::kBone);
  if (!bone) return selection;
  selection.object = bone->object;
  selection.pointOnObject = poseOfObject(bone->object, context).inverse() * bone->position;
  if (const auto named = context.entityOfObject.find(bone->object); named != context.entityOfObject.end()) selection.entity = named->second;
  return selection;
}

std::string selectionText(const Selection& selection) {
  if (!selection.marker.empty()) return selection.marker + " of " + selection.entity;
  if (!selection.entity.empty()) return selection.entity;
  return selection.object != 0 ? "bone" : "nothing";
}

SelectTool::SelectTool() { status_ = "click a bone segment or a marker to select it"; }

void SelectTool::handle(const PointerEvent& event, ToolContext& context) {
  if (event.action != PointerAction::Press || (event.buttons & button::kPrimary) == 0) return;
  context.selection = selectionUnderRay(event.origin, event.direction, context);
  status_ = context.selection.empty() ? "nothing selected" : "selected " + selectionText(context.selection);
}

void SelectTool::cancel(ToolContext& context) {
  context.selection = {};
  status_ = "nothing selected";
}

}  // namespace calvaria::interaction
