#pragma once
// Moves a cutting plane after it is drawn, as the cut is rehearsed: the plane's gizmo stands at its
// point with an arrow along the normal (the plane moves along it), two arrows in the plane (they
// slide the gizmo and the drawn square, the plane stays) and rings about the two in-plane axes
// (the plane tilts about its point). Moves go in snap steps (1 mm, 1°; Shift drags freely), one
// undo step per drag; numbers typed in the panel do the same (adjustedPlane, setCuttingPlane). The
// editing session draws the plane's curve on the bone all the while, and cuts again on release.

#include <optional>
#include <string>

#include "calvaria/interaction/gizmo_handle.hpp"
#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

// The two in-plane axes of a plane's gizmo (columns 0 and 1; the normal is column 2).
Eigen::Matrix3d planeGizmoAxes(const Plane& plane);

// `plane` moved `offsetMm` along its normal, then tilted by degrees about its first and second
// in-plane axes through its point.
Plane adjustedPlane(const Plane& plane, double offsetMm, double tiltFirstDegrees, double tiltSecondDegrees);

// Sets a cutting_plane entity's plane as one step ("move <id>"). False when there is no such entity.
bool setCuttingPlane(ToolContext& context, const std::string& id, const Plane& plane);

// The cutting plane the tool works on: the selected one, else the plan's newest; empty when the plan
// has none.
std::string planeToAdjust(const ToolContext& context);

class AdjustPlaneTool : public Tool {
 public:
  AdjustPlaneTool();

  std::string_view name() const override { return "adjust plane"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;

  void setSnap(double millimetres, double degrees) { snapMm_ = millimetres, snapDegrees_ = degrees; }
  void setGizmoSize(double millimetres) override { gizmoSize_ = millimetres; }
  bool dragging() const { return drag_.has_value(); }
  // The plane's gizmo; nullopt when the plan has no cutting plane.
  std::optional<render::Gizmo> gizmo(const ToolContext& context) const override;

 private:
  struct Drag {
    std::string plane;
    Plane start;
    Eigen::Matrix3d axes;   // the gizmo's axes at the press: the drag keeps them
    GizmoHandle handle;
    Eigen::Vector3d zeroDirection = Eigen::Vector3d::UnitX();  // rotate: where angle 0 points
    double startParameter = 0.0;
    bool moved = false;
  };
  std::optional<double> parameterOf(const PointerEvent& event, const Drag& drag) const;

  double snapMm_ = 1.0, snapDegrees_ = 1.0, gizmoSize_ = 30.0;
  std::optional<GizmoHandle> hovered_;
  std::optional<Drag> drag_;
};

}  // namespace calvaria::interaction
