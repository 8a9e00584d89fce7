#include "calvaria/interaction/move_segment_tool.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/interaction/select_tool.hpp"
#include "calvaria/planning/common/error.hpp"

namespace calvaria::interaction {
namespace {

void setPose(BoneSegmentEntity& segment, const Eigen::Isometry3d& pose) {
  segment.rotation = Eigen::Quaterniond(pose.linear()).normalized();
  segment.translation = pose.translation();
}

int axisIndex(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(axis[k]) - 1.0) < 1e-9) return k;
  return -1;
}

}  // namespace

// The bone_segment entity an index object shows; for a piece no entity names yet, the one its first
// move adds (with the id the plan hands out next), and `unnamed` set.
std::optional<BoneSegmentEntity> segmentShownBy(ObjectId object, const ToolContext& context, bool& unnamed) {
  const Plan& plan = context.history.plan();
  unnamed = false;
  if (const auto named = context.entityOfObject.find(object); named != context.entityOfObject.end())
    if (const Entity* entity = plan.findEntity(named->second))
      if (const auto* segment = std::get_if<BoneSegmentEntity>(entity)) return *segment;
  const auto piece = context.unnamedSegments.find(object);
  if (piece == context.unnamedSegments.end()) return std::nullopt;
  BoneSegmentEntity naming;
  naming.id = "bone-segment-" + std::to_string(plan.nextEntityNumber);
  naming.name = "segment " + std::to_string(plan.nextEntityNumber);
  naming.osteotomy = piece->second.osteotomy;
  naming.seed = piece->second.seed;
  unnamed = true;
  return naming;
}

// Puts the segment at `pose` in `plan`, adding `naming` first when the plan does not have it yet.
void placeSegment(Plan& plan, const std::string& id, const Eigen::Isometry3d& pose, const std::optional<BoneSegmentEntity>& naming) {
  if (naming && !entityNamed<BoneSegmentEntity>(plan, id)) {
    plan.newEntityId("bone-segment");  // the id segmentShownBy handed out
    plan.entities.push_back(*naming);
  }
  if (BoneSegmentEntity* segment = entityNamed<BoneSegmentEntity>(plan, id)) setPose(*segment, pose);
}

SegmentDisplacement displacementOf(const Eigen::Isometry3d& pose, const Eigen::Vector3d& pointOnObject) {
  SegmentDisplacement shown;
  shown.millimetres = (pose * pointOnObject - pointOnObject).norm();
  shown.degrees = Eigen::AngleAxisd(pose.linear()).angle() * 180.0 / EIGEN_PI;
  return shown;
}

bool isSegment(ObjectId object, const ToolContext& context) {
  bool unnamed = false;
  return object != 0 && segmentShownBy(object, context, unnamed).has_value();
}

std::optional<std::string> moveSegment(ToolContext& context, ObjectId object, const Eigen::Isometry3d& move) {
  bool unnamed = false;
  const std::optional<BoneSegmentEntity> segment = segmentShownBy(object, context, unnamed);
  if (!segment) return std::nullopt;
  const Eigen::Isometry3d pose = move * segment->pose();
  std::optional<BoneSegmentEntity> naming;
  if (unnamed) naming = segment;
  context.history.apply("move " + (segment->name.empty() ? segment->id : segment->name),
                        [&](Plan& plan) { placeSegment(plan, segment->id, pose, naming); });
  context.index.setPose(object, pose);
  if (unnamed) context.entityOfObject[object] = segment->id;
  if (context.selection.object == object) context.selection.entity = segment->id;
  return segment->id;
}

std::optional<std::string> nameSegmentIn(Plan& plan, ObjectId object, ToolContext& context) {
  bool unnamed = false;
  const std::optional<BoneSegmentEntity> segment = segmentShownBy(object, context, unnamed);
  if (!segment) return std::nullopt;
  if (unnamed) {
    placeSegment(plan, segment->id, segment->pose(), segment);
    context.entityOfObject[object] = segment->id;
  }
  return segment->id;
}

Eigen::Isometry3d typedMove(const Eigen::Vector3d& translationMm, const Eigen::Vector3d& rotationDegrees, const Eigen::Vector3d& pivot) {
  const auto turn = [](double degrees, const Eigen::Vector3d& axis) { return Eigen::AngleAxisd(degrees * EIGEN_PI / 180.0, axis); };
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.translate(translationMm + pivot);
  move.rotate(turn(rotationDegrees.z(), Eigen::Vector3d::UnitZ()) * turn(rotationDegrees.y(), Eigen::Vector3d::UnitY()) *
              turn(rotationDegrees.x(), Eigen::Vector3d::UnitX()));
  move.translate(-pivot);
  return move;
}

MoveSegmentTool::MoveSegmentTool() { status_ = "press on a bone segment and drag, or drag the gizmo's arrows and rings"; }

void MoveSegmentTool::setConstraint(MoveMode mode, const Eigen::Vector3d& axis) {
  if (grab_) return;  // a handle is chosen before the drag, not during it
  mode_ = mode;
  axis_ = axis.normalized();
}

std::optional<double> MoveSegmentTool::parameterOf(const PointerEvent& event, const Grab& grab) const {
  if (mode_ == MoveMode::Translate) return distanceAlongAxis(event.origin, event.direction, grab.pivot, axis_);
  return angleAboutAxis(event.origin, event.direction, grab.pivot, axis_, referenceDirection_);
}

int MoveSegmentTool::activeAxis() const {
  if (grab_) return axisIndex(axis_);
  return hovered_ ? hovered_->axis : -1;
}

std::optional<render::Gizmo> MoveSegmentTool::gizmo(const ToolContext& context) const {
  const Selection& selected = context.selection;
  if (!selected.pointOnObject || !isSegment(selected.object, context)) return std::nullopt;
  render::Gizmo shown;
  shown.origin = interaction::toGlm(poseOfObject(selected.object, context) * *selected.pointOnObject);
  shown.size = float(gizmoSize_);
  shown.rotate = true;
  shown.activeAxis = activeAxis();
  return shown;
}

void MoveSegmentTool::startGrab(const PointerEvent& event, ToolContext& context, ObjectId object, const Eigen::Vector3d& pivot) {
  std::optional<SegmentDrag> drag = SegmentDrag::begin(object, pivot, context);
  if (!drag) return;
  const Eigen::Vector3d pivotUnmoved = drag->startPose().inverse() * pivot;
  Grab grab{std::move(*drag), pivot, pivotUnmoved, 0.0};
  referenceDirection_ = axis_.unitOrthogonal();
  if (mode_ == MoveMode::Rotate) {
    // Angle 0 toward where the pointer is: the first drag step starts from there.
    const Eigen::Vector3d toPointer = (event.origin - grab.pivot) - axis_.dot(event.origin - grab.pivot) * axis_;
    if (toPointer.norm() > 1e-9) referenceDirection_ = toPointer.normalized();
  }
  grab.startParameter = parameterOf(event, grab).value_or(0.0);
  status_ = "moving " + grab.drag.segment();
  grab_ = std::move(grab);
}

void MoveSegmentTool::handle(const PointerEvent& event, ToolContext& context) {
  if (event.action == PointerAction::Hover && !grab_) {
    const std::optional<render::Gizmo> shown = gizmo(context);
    hovered_ = shown ? gizmoHandleUnderRay(*shown, event.origin, event.direction) : std::nullopt;
    return;
  }
  if (event.action == PointerAction::Press && (event.buttons & button::kPrimary) != 0 && !grab_) {
    // A gizmo handle first: it stands in front of the bone it moves.
    if (const std::optional<render::Gizmo> shown = gizmo(context))
      if (const std::optional<GizmoHandle> handle = gizmoHandleUnderRay(*shown, event.origin, event.direction)) {
        mode_ = handle->mode;
        axis_ = Eigen::Vector3d::Unit(handle->axis);
        startGrab(event, context, context.selection.object, interaction::toEigen(shown->origin));
        return;
      }
    const std::optional<PickResult> hit = context.index.pick(event.origin, event.direction, layer::kBone);
    if (!hit || !isSegment(hit->object, context)) {
      status_ = hit ? "that is not a bone segment: cut the bone first" : "no bone under the pointer";
      return;
    }
    startGrab(event, context, hit->object, hit->position);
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
    grab_->drag.moveBy(move, context);
    const SegmentDisplacement shown = *displacement();
    status_ = fmt::format("{}: {:.1f} mm, {:.1f}°", grab_->drag.segment(), shown.millimetres, shown.degrees);
    return;
  }
  if (event.action == PointerAction::Release) {
    grab_->drag.finish(context);
    status_ = fmt::format("moved {}", grab_->drag.segment());
    grab_.reset();
  }
}

void MoveSegmentTool::cancel(ToolContext& context) {
  if (!grab_) return;
  grab_->drag.cancel(context);
  status_ = "move undone";
  grab_.reset();
}

std::string MoveSegmentTool::statusLine(const ToolContext& context) const {
  if (grab_ || !context.selection.pointOnObject || !isSegment(context.selection.object, context)) return status_;
  const SegmentDisplacement shown = displacementOf(poseOfObject(context.selection.object, context), *context.selection.pointOnObject);
  return fmt::format("{}: {:.1f} mm, {:.1f}° from where the cut left it", selectionText(context.selection), shown.millimetres, shown.degrees);
}

std::optional<SegmentDisplacement> MoveSegmentTool::displacement() const {
  if (!grab_) return std::nullopt;
  return displacementOf(grab_->drag.pose(), grab_->pivotUnmoved);
}

}  // namespace calvaria::interaction
