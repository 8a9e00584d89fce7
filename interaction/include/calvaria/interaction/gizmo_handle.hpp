#pragma once
// The handles of the move/rotate gizmo and the geometry of dragging them: which arrow (translate
// along its axis) or ring (rotate about it) a pointer's ray meets, how far along an axis a ray
// points, and at what angle about an axis. The move segment and the adjust plane tools share them,
// so that a handle reacts the same way whatever it moves.

#include <Eigen/Core>
#include <optional>

#include "calvaria/scene/scene.hpp"

namespace calvaria::interaction {

enum class MoveMode { Translate, Rotate };

struct GizmoHandle {
  MoveMode mode = MoveMode::Translate;
  int axis = 0;  // column of the gizmo's axes
};

// How near (a fraction of the gizmo's size) a ray must pass a handle to take it: about the width
// the handles are drawn, at any zoom, since the viewer sizes the gizmo to the view.
inline constexpr double kGizmoHandleTolerance = 0.08;

// The handle the ray meets first, among the arrows and, when the gizmo rotates, the rings its
// ringMask shows; nullopt when it passes them all.
std::optional<GizmoHandle> gizmoHandleUnderRay(const render::Gizmo& gizmo, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

// Where along the axis line through `pivot` the ray passes nearest (mm from the pivot); nullopt
// when the ray runs along the axis.
std::optional<double> distanceAlongAxis(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& pivot,
                                        const Eigen::Vector3d& axis);

// The angle (degrees, right-handed about the unit `axis`) from `zeroDirection` to where the ray
// meets the plane through `pivot` perpendicular to the axis; nullopt when the ray runs in that plane.
std::optional<double> angleAboutAxis(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& pivot,
                                     const Eigen::Vector3d& axis, const Eigen::Vector3d& zeroDirection);

// `value` to the nearest whole `step` (none when step is 0 or `free`, the Shift key).
double snapped(double value, double step, bool free);

// How large (mm) a gizmo at `point` looks a fixed share of the picture high: the camera's
// projection gives the millimetres a picture spans at that depth.
double gizmoSizeFor(const render::CameraView& camera, const Eigen::Vector3d& point, double shareOfHeight = 0.12);

}  // namespace calvaria::interaction
