#include "calvaria/interaction/cut_path_tool.hpp"

#include <fmt/format.h>

namespace calvaria::interaction {

CutPathTool::CutPathTool(LayerMask layers) : layers_(layers) {
  status_ = "click points along the cut; click the first again to close it, or finish";
}

void CutPathTool::handle(const PointerEvent& event, ToolContext& context) {
  const std::optional<PickResult> hit = clickedOn(event, context, layers_);
  if (!hit) return;
  if (points_.size() >= 3 && (hit->position - points_.front()).norm() <= kClosePathDistanceMm) {
    addPath(true, context);
    return;
  }
  points_.push_back(hit->position);
  status_ = fmt::format("{} point{}; click the first again to close, or finish", points_.size(), points_.size() == 1 ? "" : "s");
}

std::optional<std::string> CutPathTool::finish(ToolContext& context) {
  if (points_.size() < 2) {
    status_ = "click at least two points along the cut first";
    return std::nullopt;
  }
  return addPath(false, context);
}

void CutPathTool::cancel(ToolContext&) {
  points_.clear();
  status_ = "points dropped";
}

std::optional<std::string> CutPathTool::addPath(bool closed, ToolContext& context) {
  std::string id;
  context.history.apply(closed ? "add closed cut path" : "add cut path", [&](Plan& plan) {
    id = plan.newEntityId("cut-path");
    plan.entities.push_back(CutPathEntity{id, "", points_, closed});
  });
  status_ = fmt::format("added {} ({} points, {})", id, points_.size(), closed ? "closed" : "open");
  points_.clear();
  return id;
}

}  // namespace calvaria::interaction
