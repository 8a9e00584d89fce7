#include "calvaria/interaction/cutting_plane_tool.hpp"

#include <fmt/format.h>

#include "calvaria/planning/geometry/plane_fit.hpp"

namespace calvaria::interaction {

CuttingPlaneTool::CuttingPlaneTool(CuttingPlaneMethod method, LayerMask layers) : method_(method), layers_(layers) {
  status_ = method_ == CuttingPlaneMethod::ThreePoints ? "click three points on the bone" : "click points along the cut, then finish";
}

void CuttingPlaneTool::handle(const PointerEvent& event, ToolContext& context) {
  const std::optional<PickResult> hit = clickedOn(event, context, layers_);
  if (!hit) return;
  points_.push_back(hit->position);
  normals_.push_back(hit->normal);
  if (method_ == CuttingPlaneMethod::PerpendicularToBone) {
    status_ = fmt::format("{} point{}; finish to fit the plane", points_.size(), points_.size() == 1 ? "" : "s");
    return;
  }
  if (points_.size() < 3) {
    status_ = fmt::format("{} of 3 points", points_.size());
    return;
  }
  const std::optional<Plane> plane = planeThroughPoints(points_[0], points_[1], points_[2]);
  points_.clear(), normals_.clear();
  if (!plane) {
    status_ = "the three points lie almost on one line: click three again";
    return;
  }
  addPlane(*plane, context);
}

std::optional<std::string> CuttingPlaneTool::finish(ToolContext& context) {
  if (method_ != CuttingPlaneMethod::PerpendicularToBone || points_.size() < 2) {
    status_ = "click at least two points along the cut first";
    return std::nullopt;
  }
  const std::optional<PerpendicularPlaneFit> fit = fitPerpendicularPlane(points_, normals_);
  points_.clear(), normals_.clear();
  if (!fit) {
    status_ = "no plane fits these points: click them again, farther apart";
    return std::nullopt;
  }
  std::optional<std::string> id = addPlane(fit->plane, context);
  if (id) status_ += fmt::format(" (points {:.2f} mm RMS off it)", fit->rmsDistanceMm);
  return id;
}

void CuttingPlaneTool::cancel(ToolContext&) {
  points_.clear(), normals_.clear();
  status_ = "points dropped";
}

std::optional<std::string> CuttingPlaneTool::addPlane(const Plane& plane, ToolContext& context) {
  std::string id;
  context.history.apply("add cutting plane", [&](Plan& plan) {
    id = plan.newEntityId("cutting-plane");
    plan.entities.push_back(CuttingPlaneEntity{id, "", plane});
  });
  context.selection = Selection{0, std::nullopt, id, {}};  // what the adjust plane tool and the panel then work on
  status_ = "added " + id;
  return id;
}

}  // namespace calvaria::interaction
