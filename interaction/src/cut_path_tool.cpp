#include "calvaria/interaction/cut_path_tool.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace calvaria::interaction {

CutPathTool::CutPathTool(LayerMask layers) : layers_(layers) {
  status_ = "click points along the cut; click the first again to close it, or finish; drag a path's point to move it, Ctrl+click to delete, Shift+click to add";
}

void CutPathTool::handle(const PointerEvent& event, ToolContext& context) {
  if (grabbed_ && event.action == PointerAction::Drag) {
    const std::optional<PickResult> bone = context.index.pick(event.origin, event.direction, layers_);
    if (!bone) return;
    const GrabbedPoint grabbed = *grabbed_;
    context.history.update([&](Plan& plan) {
      if (CutPathEntity* path = entityNamed<CutPathEntity>(plan, grabbed.path)) path->points[grabbed.index] = bone->position;
    });
    grabbed_->moved = true;
    status_ = fmt::format("point {} of {} at ({:.1f}, {:.1f}, {:.1f}) mm", grabbed.index + 1, grabbed.path, bone->position.x(), bone->position.y(),
                          bone->position.z());
    return;
  }
  if (grabbed_ && event.action == PointerAction::Release) {
    // A press on a point without moving it makes no step.
    if (grabbed_->moved) {
      context.history.commit();
      status_ = fmt::format("moved point {} of {}", grabbed_->index + 1, grabbed_->path);
    } else {
      context.history.cancel();
    }
    grabbed_.reset();
    return;
  }
  const std::optional<PickResult> hit = clickedOn(event, context, layers_);
  if (!hit) return;
  if (points_.empty() && editPath(event, hit->position, context)) return;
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

bool CutPathTool::editPath(const PointerEvent& event, const Eigen::Vector3d& at, ToolContext& context) {
  // The nearest point of any path within reach, and (for Shift) the nearest stretch.
  const CutPathEntity* nearest = nullptr;
  std::size_t index = 0, after = 0;
  double pointDistance = kGrabPathPointMm, stretchDistance = kGrabPathPointMm;
  const CutPathEntity* stretchOf = nullptr;
  for (const Entity& entity : context.history.plan().entities) {
    const auto* path = std::get_if<CutPathEntity>(&entity);
    if (!path) continue;
    const std::size_t n = path->points.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (const double d = (path->points[k] - at).norm(); d <= pointDistance) pointDistance = d, nearest = path, index = k;
      if (k + 1 == n && !path->closed) continue;
      const Eigen::Vector3d a = path->points[k], b = path->points[(k + 1) % n];
      const double t = std::clamp((at - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-12), 0.0, 1.0);
      if (const double d = (a + t * (b - a) - at).norm(); d <= stretchDistance) stretchDistance = d, stretchOf = path, after = k;
    }
  }
  if ((event.modifiers & modifier::kShift) != 0) {
    if (!stretchOf) return false;
    const std::string id = stretchOf->id;
    context.history.apply(fmt::format("add a point to {}", id), [&](Plan& plan) {
      if (CutPathEntity* path = entityNamed<CutPathEntity>(plan, id)) path->points.insert(path->points.begin() + std::ptrdiff_t(after + 1), at);
    });
    status_ = fmt::format("added point {} to {}", after + 2, id);
    return true;
  }
  if (!nearest) return false;
  const std::string id = nearest->id;
  if ((event.modifiers & modifier::kControl) != 0) {
    if (nearest->points.size() <= (nearest->closed ? 3u : 2u)) {
      status_ = fmt::format("{} keeps its last {} points", id, nearest->points.size());
      return true;
    }
    context.history.apply(fmt::format("delete point {} of {}", index + 1, id), [&](Plan& plan) {
      if (CutPathEntity* path = entityNamed<CutPathEntity>(plan, id)) path->points.erase(path->points.begin() + std::ptrdiff_t(index));
    });
    status_ = fmt::format("deleted point {} of {}", index + 1, id);
    return true;
  }
  grabbed_ = GrabbedPoint{id, index, false};
  context.history.begin(fmt::format("move point {} of {}", index + 1, id));
  status_ = fmt::format("dragging point {} of {} along the bone", index + 1, id);
  return true;
}

void CutPathTool::cancel(ToolContext& context) {
  if (grabbed_) context.history.cancel();
  grabbed_.reset();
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
