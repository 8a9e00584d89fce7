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
  bool unnamed = false;
  const std::optional<BoneSegmentEntity> segment = segmentShownBy(*object, context, unnamed);
  if (!segment) {
    status_ = "that is not a bone segment: cut the bone first";
    return false;
  }
  pendingName_.reset();
  if (unnamed) pendingName_ = segment;
  Held held;
  held.object = *object;
  held.segment = segment->id;
  held.handAtClose = hand;
  held.point = point;
  held.startPose = held.pose = segment->pose();
  held_ = held;
  context.selection.object = *object;
  context.selection.entity = unnamed ? std::string() : segment->id;
  context.selection.marker.clear();
  context.selection.pointOnObject = held.startPose.inverse() * point;
  context.history.begin("move " + (segment->name.empty() ? segment->id : segment->name));
  status_ = "holding " + segment->id;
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
  held.pose = move * held.startPose;
  held.moved = true;
  const std::string id = held.segment;
  const Eigen::Isometry3d pose = held.pose;
  context.history.update([&](Plan& plan) { placeSegment(plan, id, pose, pendingName_); });
  context.index.setPose(held.object, pose);
  const SegmentDisplacement shown = *displacement();
  status_ = fmt::format("{}: {:.1f} mm, {:.1f}°", id, shown.millimetres, shown.degrees);
  return stepped;
}

void HandGrab::open(ToolContext& context) {
  if (!held_) return;
  if (pendingName_ && context.history.plan().findEntity(pendingName_->id)) {
    context.entityOfObject[held_->object] = pendingName_->id;
    context.selection.entity = pendingName_->id;
  }
  pendingName_.reset();
  if (held_->moved) {
    context.history.commit();
    const SegmentDisplacement shown = *displacement();
    status_ = fmt::format("moved {} {:.1f} mm, {:.1f}°", held_->segment, shown.millimetres, shown.degrees);
  } else {
    context.history.cancel();
    status_ = "let go of " + held_->segment;
  }
  held_.reset();
}

void HandGrab::cancel(ToolContext& context) {
  if (!held_) return;
  context.history.cancel();
  context.index.setPose(held_->object, held_->startPose);
  pendingName_.reset();
  status_ = "move undone";
  held_.reset();
}

std::optional<SegmentDisplacement> HandGrab::displacement() const {
  if (!held_) return std::nullopt;
  return displacementOf(held_->pose * held_->startPose.inverse(), held_->point);
}

std::optional<Eigen::Vector3d> HandGrab::heldPoint() const {
  if (!held_) return std::nullopt;
  return held_->pose * held_->startPose.inverse() * held_->point;
}

}  // namespace calvaria::interaction
