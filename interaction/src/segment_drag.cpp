#include "calvaria/interaction/segment_drag.hpp"

#include "calvaria/interaction/move_segment_tool.hpp"

namespace calvaria::interaction {

std::optional<SegmentDrag> SegmentDrag::begin(ObjectId object, const Eigen::Vector3d& point, ToolContext& context) {
  bool unnamed = false;
  const std::optional<BoneSegmentEntity> segment = segmentShownBy(object, context, unnamed);
  if (!segment) return std::nullopt;
  SegmentDrag drag;
  drag.object_ = object;
  drag.segment_ = segment->id;
  drag.startPose_ = drag.pose_ = segment->pose();
  if (unnamed) drag.pendingName_ = segment;
  context.selection.object = object;
  context.selection.entity = unnamed ? std::string() : segment->id;
  context.selection.marker.clear();
  context.selection.pointOnObject = drag.startPose_.inverse() * point;
  context.history.begin("move " + (segment->name.empty() ? segment->id : segment->name));
  return drag;
}

void SegmentDrag::moveBy(const Eigen::Isometry3d& move, ToolContext& context) {
  pose_ = move * startPose_;
  moved_ = true;
  context.history.update([&](Plan& plan) { placeSegment(plan, segment_, pose_, pendingName_); });
  context.index.setPose(object_, pose_);
}

void SegmentDrag::finish(ToolContext& context) {
  if (pendingName_ && context.history.plan().findEntity(pendingName_->id)) {
    context.entityOfObject[object_] = pendingName_->id;
    context.selection.entity = pendingName_->id;
  }
  pendingName_.reset();
  if (moved_) context.history.commit();
  else context.history.cancel();
}

void SegmentDrag::cancel(ToolContext& context) {
  context.history.cancel();
  context.index.setPose(object_, startPose_);
  pendingName_.reset();
}

}  // namespace calvaria::interaction
