#include "calvaria/interaction/move_segment_tool.hpp"

#include <fmt/format.h>

#include <cmath>

#include "calvaria/planning/error.hpp"

namespace calvaria::interaction {
namespace {

double snapped(double value, double step, bool free) { return free || step <= 0.0 ? value : std::round(value / step) * step; }

BoneSegmentEntity* segmentNamed(Plan& plan, const std::string& id) {
  for (Entity& entity : plan.entities)
    if (auto* segment = std::get_if<BoneSegmentEntity>(&entity); segment && segment->id == id) return segment;
  return nullptr;
}

void setPose(BoneSegmentEntity& segment, const Eigen::Isometry3d& pose) {
  segment.rotation = Eigen::Quaterniond(pose.linear()).normalized();
  segment.translation = pose.translation();
}

}  // namespace

MoveSegmentTool::MoveSegmentTool() { status_ = "press on a bone segment and drag"; }

void MoveSegmentTool::setConstraint(MoveMode mode, const Eigen::Vector3d& axis) {
  if (grab_) return;  // a handle is chosen before the drag, not during it
  mode_ = mode;
  axis_ = axis.normalized();
}

std::optional<double> MoveSegmentTool::parameterOf(const PointerEvent& event, const Grab& grab) const {
  const Eigen::Vector3d d = event.direction.normalized(), w = grab.pivot - event.origin;
  if (mode_ == MoveMode::Translate) {
    // The point of the axis line through the pivot nearest the pointer's ray.
    const double b = axis_.dot(d), denominator = 1.0 - b * b;
    if (denominator < 1e-6) return std::nullopt;  // looking along the axis: no way to tell
    return (b * d.dot(w) - axis_.dot(w)) / denominator;
  }
  // Rotate: where the ray meets the plane through the pivot perpendicular to the axis, as an angle.
  const double facing = axis_.dot(d);
  if (std::abs(facing) < 1e-6) return std::nullopt;  // the ray runs in that plane
  const Eigen::Vector3d onPlane = event.origin + (axis_.dot(w) / facing) * d - grab.pivot;
  const Eigen::Vector3d zero = referenceDirection_, quarter = axis_.cross(referenceDirection_);
  return std::atan2(onPlane.dot(quarter), onPlane.dot(zero)) * 180.0 / EIGEN_PI;
}

void MoveSegmentTool::handle(const PointerEvent& event, ToolContext& context) {
  if (event.action == PointerAction::Press && (event.buttons & button::kPrimary) != 0 && !grab_) {
    const std::optional<PickResult> hit = context.index.pick(event.origin, event.direction, layer::kBone);
    const Plan& plan = context.history.plan();
    const auto entity = hit ? context.entityOfObject.find(hit->object) : context.entityOfObject.end();
    const Entity* found = entity != context.entityOfObject.end() ? plan.findEntity(entity->second) : nullptr;
    const BoneSegmentEntity* segment = found ? std::get_if<BoneSegmentEntity>(found) : nullptr;
    // A piece no entity names yet is named by this move: the id the plan hands out next.
    BoneSegmentEntity naming;
    const auto unnamed = hit && !segment ? context.unnamedSegments.find(hit->object) : context.unnamedSegments.end();
    if (!segment && unnamed != context.unnamedSegments.end()) {
      naming.id = "bone-segment-" + std::to_string(plan.nextEntityNumber);
      naming.name = "segment " + std::to_string(plan.nextEntityNumber);
      naming.osteotomy = unnamed->second.osteotomy;
      naming.seed = unnamed->second.seed;
      segment = &naming;
      pendingName_ = naming;
    } else {
      pendingName_.reset();
    }
    if (!segment) {
      status_ = hit ? "that is not a bone segment: cut the bone first" : "no bone under the pointer";
      return;
    }
    Grab grab;
    grab.object = hit->object;
    grab.segment = segment->id;
    grab.pivot = hit->position;
    grab.startPose = grab.pose = segment->pose();
    grab.pivotUnmoved = grab.startPose.inverse() * grab.pivot;
    referenceDirection_ = axis_.unitOrthogonal();
    if (mode_ == MoveMode::Rotate) {
      // Angle 0 toward where the pointer is: the first drag step starts from there.
      const Eigen::Vector3d toPointer = (event.origin - grab.pivot) - axis_.dot(event.origin - grab.pivot) * axis_;
      if (toPointer.norm() > 1e-9) referenceDirection_ = toPointer.normalized();
    }
    grab.startParameter = parameterOf(event, grab).value_or(0.0);
    grab_ = grab;
    context.history.begin("move " + (segment->name.empty() ? segment->id : segment->name));
    status_ = "moving " + segment->id;
    return;
  }
  if (!grab_) return;
  if (event.action == PointerAction::Drag) {
    const std::optional<double> parameter = parameterOf(event, *grab_);
    if (!parameter) return;
    const bool free = (event.modifiers & modifier::kShift) != 0;
    Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
    if (mode_ == MoveMode::Translate) {
      move.translate(snapped(*parameter - grab_->startParameter, snap_.millimetres, free) * axis_);
    } else {
      double turn = *parameter - grab_->startParameter;
      turn -= 360.0 * std::round(turn / 360.0);  // the short way round
      const double degrees = snapped(turn, snap_.degrees, free);
      move.translate(grab_->pivot);
      move.rotate(Eigen::AngleAxisd(degrees * EIGEN_PI / 180.0, axis_));
      move.translate(-grab_->pivot);
    }
    grab_->pose = move * grab_->startPose;
    grab_->moved = true;
    const std::string id = grab_->segment;
    const Eigen::Isometry3d pose = grab_->pose;
    context.history.update([&](Plan& plan) {
      if (pendingName_ && !segmentNamed(plan, id)) {
        plan.newEntityId("bone-segment");  // the id taken at the press
        plan.entities.push_back(*pendingName_);
      }
      if (BoneSegmentEntity* segment = segmentNamed(plan, id)) setPose(*segment, pose);
    });
    context.index.setPose(grab_->object, pose);
    const SegmentDisplacement shown = *displacement();
    status_ = fmt::format("{}: {:.1f} mm, {:.1f}°", id, shown.millimetres, shown.degrees);
    return;
  }
  if (event.action == PointerAction::Release) {
    if (pendingName_ && context.history.plan().findEntity(pendingName_->id)) context.entityOfObject[grab_->object] = pendingName_->id;
    pendingName_.reset();
    if (grab_->moved) context.history.commit();
    else context.history.cancel();
    status_ = fmt::format("moved {}", grab_->segment);
    grab_.reset();
  }
}

void MoveSegmentTool::cancel(ToolContext& context) {
  if (!grab_) return;
  context.history.cancel();
  context.index.setPose(grab_->object, grab_->startPose);
  pendingName_.reset();
  status_ = "move undone";
  grab_.reset();
}

std::optional<SegmentDisplacement> MoveSegmentTool::displacement() const {
  if (!grab_) return std::nullopt;
  SegmentDisplacement shown;
  shown.millimetres = (grab_->pose * grab_->pivotUnmoved - grab_->pivotUnmoved).norm();
  shown.degrees = Eigen::AngleAxisd(grab_->pose.linear()).angle() * 180.0 / EIGEN_PI;
  return shown;
}

}  // namespace calvaria::interaction
