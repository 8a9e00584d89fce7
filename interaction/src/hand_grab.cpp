#include "calvaria/interaction/hand_grab.hpp"

#include <fmt/format.h>

#include <cmath>

#include "calvaria/interaction/gizmo_handle.hpp"

namespace calvaria::interaction {

bool HandGrab::close(const Eigen::Isometry3d& hand, const Eigen::Vector3d& aimOrigin, const Eigen::Vector3d& aimDirection,
                     ToolContext& context) {
  if (held_) return true;
  // The bone the hand is in or touches, else the bone it points at.
  std::optional<ObjectId> object;
  Eigen::Vector3d point;
  if (const auto near = context.index.closestPoint(hand.translation(), layer::kBone, kGrabReachMillimetres)) {
    object = near->object;
    point = near->position;
  } else if (const auto hit = context.index.pick(aimOrigin, aimDirection, layer::kBone)) {
    object = hit->object;
    point = hit->position;
  }
  if (!object) {
    status_ = "no bone in reach or under the ray";
    return false;
  }
  std::optional<SegmentDrag> drag = SegmentDrag::begin(*object, point, context);
  if (!drag) {
    status_ = "that is not a bone segment: cut the bone first";
    return false;
  }
  status_ = "holding " + drag->segment();
  held_ = Held{std::move(*drag), hand, point, Eigen::Vector3d::Zero(), 0.0};
  return true;
}

bool HandGrab::follow(const Eigen::Isometry3d& hand, ToolContext& context, bool free) {
  if (!held_) return false;
  Held& held = *held_;
  // The hand's motion since it closed, as a turn about the held point and a shift of that point.
  const Eigen::Isometry3d motion = hand * held.handAtClose.inverse();
  Eigen::AngleAxisd turn(motion.linear());
  const Eigen::Vector3d shift = motion * held.point - held.point;
  Eigen::Vector3d snappedShift;
  for (int k = 0; k < 3; ++k) snappedShift[k] = snapped(shift[k], snap_.millimetres, free);
  const double degrees = snapped(turn.angle() * 180.0 / EIGEN_PI, snap_.degrees, free);
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.translate(held.point + snappedShift);
  move.rotate(Eigen::AngleAxisd(degrees * EIGEN_PI / 180.0, turn.axis()));
  move.translate(-held.point);
  const bool stepped = !snappedShift.isApprox(held.snappedShift, 1e-9) || std::abs(degrees - held.snappedDegrees) > 1e-9;
  held.snappedShift = snappedShift;
  held.snappedDegrees = degrees;
  if (!stepped) return false;
  held.drag.moveBy(move, context);
  const SegmentDisplacement shown = *displacement();
  status_ = fmt::format("{}: {:.1f} mm, {:.1f}°", held.drag.segment(), shown.millimetres, shown.degrees);
  return stepped;
}

void HandGrab::open(ToolContext& context) {
  if (!held_) return;
  held_->drag.finish(context);
  if (held_->drag.moved()) {
    const SegmentDisplacement shown = *displacement();
    status_ = fmt::format("moved {} {:.1f} mm, {:.1f}°", held_->drag.segment(), shown.millimetres, shown.degrees);
  } else {
    status_ = "let go of " + held_->drag.segment();
  }
  held_.reset();
}

void HandGrab::cancel(ToolContext& context) {
  if (!held_) return;
  held_->drag.cancel(context);
  status_ = "move undone";
  held_.reset();
}

std::optional<SegmentDisplacement> HandGrab::displacement() const {
  if (!held_) return std::nullopt;
  return displacementOf(held_->drag.pose() * held_->drag.startPose().inverse(), held_->point);
}

std::optional<Eigen::Vector3d> HandGrab::heldPoint() const {
  if (!held_) return std::nullopt;
  return held_->drag.pose() * held_->drag.startPose().inverse() * held_->point;
}

}  // namespace calvaria::interaction
