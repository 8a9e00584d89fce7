#include "calvaria/interaction/adjust_plane_tool.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

#include "calvaria/interaction/render_interop.hpp"

namespace calvaria::interaction {
namespace {

Eigen::AngleAxisd turn(double degrees, const Eigen::Vector3d& axis) { return Eigen::AngleAxisd(degrees * EIGEN_PI / 180.0, axis); }

}  // namespace

Eigen::Matrix3d planeGizmoAxes(const Plane& plane) {
  Eigen::Matrix3d axes;
  const Eigen::Vector3d n = plane.normal.normalized(), u = n.unitOrthogonal();
  axes << u, n.cross(u), n;
  return axes;
}

Plane adjustedPlane(const Plane& plane, double offsetMm, double tiltFirstDegrees, double tiltSecondDegrees) {
  const Eigen::Matrix3d axes = planeGizmoAxes(plane);
  Plane moved;
  moved.point = plane.point + offsetMm * axes.col(2);
  moved.normal = (turn(tiltSecondDegrees, axes.col(1)) * turn(tiltFirstDegrees, axes.col(0)) * axes.col(2)).normalized();
  return moved;
}

bool setCuttingPlane(ToolContext& context, const std::string& id, const Plane& plane) {
  if (!entityNamed<CuttingPlaneEntity>(context.history.plan(), id)) return false;
  context.history.apply("move " + id, [&](Plan& plan) { entityNamed<CuttingPlaneEntity>(plan, id)->plane = plane; });
  return true;
}

std::string planeToAdjust(const ToolContext& context) {
  const Plan& plan = context.history.plan();
  if (entityNamed<CuttingPlaneEntity>(plan, context.selection.entity)) return context.selection.entity;
  std::string newest;
  for (const Entity& entity : plan.entities)
    if (const auto* plane = std::get_if<CuttingPlaneEntity>(&entity)) newest = plane->id;
  return newest;
}

AdjustPlaneTool::AdjustPlaneTool() {
  status_ = "drag the plane's arrow to move it along its normal, a ring to tilt it";
}

std::optional<render::Gizmo> AdjustPlaneTool::gizmo(const ToolContext& context) const {
  const CuttingPlaneEntity* entity = entityNamed<CuttingPlaneEntity>(context.history.plan(), drag_ ? drag_->plane : planeToAdjust(context));
  if (!entity) return std::nullopt;
  const Eigen::Matrix3d axes = drag_ ? drag_->axes : planeGizmoAxes(entity->plane);
  render::Gizmo shown;
  shown.origin = interaction::toGlm(entity->plane.point);
  for (int k = 0; k < 3; ++k) shown.axes[k] = interaction::toGlm(Eigen::Vector3d(axes.col(k)));
  shown.size = float(gizmoSize_);
  shown.rotate = true;
  shown.ringMask = 0b011u;  // a turn about the normal leaves the plane as it is
  shown.activeAxis = drag_ ? drag_->handle.axis : hovered_ ? hovered_->axis : -1;
  return shown;
}

std::optional<double> AdjustPlaneTool::parameterOf(const PointerEvent& event, const Drag& drag) const {
  const Eigen::Vector3d axis = drag.axes.col(drag.handle.axis);
  if (drag.handle.mode == MoveMode::Translate) return distanceAlongAxis(event.origin, event.direction, drag.start.point, axis);
  return angleAboutAxis(event.origin, event.direction, drag.start.point, axis, drag.zeroDirection);
}

void AdjustPlaneTool::handle(const PointerEvent& event, ToolContext& context) {
  if (event.action == PointerAction::Hover && !drag_) {
    const std::optional<render::Gizmo> shown = gizmo(context);
    hovered_ = shown ? gizmoHandleUnderRay(*shown, event.origin, event.direction) : std::nullopt;
    return;
  }
  if (event.action == PointerAction::Press && (event.buttons & button::kPrimary) != 0 && !drag_) {
    const std::string id = planeToAdjust(context);
    const std::optional<render::Gizmo> shown = gizmo(context);
    if (!shown) {
      status_ = "draw a cutting plane first (c or p)";
      return;
    }
    const std::optional<GizmoHandle> handle = gizmoHandleUnderRay(*shown, event.origin, event.direction);
    if (!handle) {
      status_ = "press on the plane's arrow or on one of its rings";
      return;
    }
    Drag drag;
    drag.plane = id;
    drag.start = entityNamed<CuttingPlaneEntity>(context.history.plan(), id)->plane;
    drag.axes = planeGizmoAxes(drag.start);
    drag.handle = *handle;
    if (handle->mode == MoveMode::Rotate) {
      // Angle 0 toward the pointer's side of the ring, so that the first drag step starts there.
      const Eigen::Vector3d axis = drag.axes.col(handle->axis), w = event.origin - drag.start.point;
      const Eigen::Vector3d toPointer = w - axis.dot(w) * axis;
      drag.zeroDirection = toPointer.norm() > 1e-9 ? Eigen::Vector3d(toPointer.normalized()) : Eigen::Vector3d(axis.unitOrthogonal());
    }
    drag.startParameter = parameterOf(event, drag).value_or(0.0);
    drag_ = drag;
    context.selection = Selection{0, std::nullopt, id, {}};
    context.history.begin("move " + id);
    status_ = "moving " + id;
    return;
  }
  if (!drag_) return;
  if (event.action == PointerAction::Drag) {
    const std::optional<double> parameter = parameterOf(event, *drag_);
    if (!parameter) return;
    const bool free = (event.modifiers & modifier::kShift) != 0;
    const Eigen::Vector3d axis = drag_->axes.col(drag_->handle.axis);
    Plane plane = drag_->start;
    double shown = 0.0;
    if (drag_->handle.mode == MoveMode::Translate) {
      shown = snapped(*parameter - drag_->startParameter, snapMm_, free);
      plane.point += shown * axis;
    } else {
      double degrees = *parameter - drag_->startParameter;
      degrees -= 360.0 * std::round(degrees / 360.0);  // the short way round
      shown = snapped(degrees, snapDegrees_, free);
      plane.normal = (turn(shown, axis) * plane.normal).normalized();
    }
    drag_->moved = true;
    const std::string id = drag_->plane;
    context.history.update([&](Plan& edited) {
      if (CuttingPlaneEntity* entity = entityNamed<CuttingPlaneEntity>(edited, id)) entity->plane = plane;
    });
    const char* what = drag_->handle.mode == MoveMode::Rotate ? "tilted" : drag_->handle.axis == 2 ? "moved" : "slid";
    status_ = fmt::format("{} {} {:.1f} {}", id, what, shown, drag_->handle.mode == MoveMode::Rotate ? "°" : "mm");
    return;
  }
  if (event.action == PointerAction::Release) {
    if (drag_->moved) context.history.commit();
    else context.history.cancel();
    drag_.reset();
  }
}

void AdjustPlaneTool::cancel(ToolContext& context) {
  if (!drag_) return;
  context.history.cancel();
  drag_.reset();
  status_ = "plane put back";
}

}  // namespace calvaria::interaction
