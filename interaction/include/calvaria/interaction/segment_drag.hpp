#pragma once
// One move of a bone segment from the press (or the closed hand) to the release: the history step it
// is, the pose it started from, and the name a piece no bone_segment entity names gets when the move
// is kept. The move-segment tool and the headset's hand grab each work out the motion their own way
// (an arrow, a ring, the hand) and move the segment through one of these, so a segment moves, is
// named, undone and selected the same way whatever moved it.

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

class SegmentDrag {
 public:
  // Starts moving the segment `object` shows, taken at `point` (world mm): selects it there and
  // opens the step "move <segment>". nullopt (and nothing changes) when the object is no segment.
  static std::optional<SegmentDrag> begin(ObjectId object, const Eigen::Vector3d& point, ToolContext& context);

  // Puts the segment at `move` (a rigid motion of the world) applied to where it started: the plan's
  // pose and the index's together.
  void moveBy(const Eigen::Isometry3d& move, ToolContext& context);
  // Keeps the move as one undo step, naming the piece; a drag that never moved changes nothing.
  void finish(ToolContext& context);
  // Drops the move: the segment goes back.
  void cancel(ToolContext& context);

  ObjectId object() const { return object_; }
  const std::string& segment() const { return segment_; }  // the bone_segment entity's id
  const Eigen::Isometry3d& startPose() const { return startPose_; }
  const Eigen::Isometry3d& pose() const { return pose_; }
  bool moved() const { return moved_; }

 private:
  SegmentDrag() = default;
  ObjectId object_ = 0;
  std::string segment_;
  Eigen::Isometry3d startPose_ = Eigen::Isometry3d::Identity(), pose_ = Eigen::Isometry3d::Identity();
  bool moved_ = false;
  std::optional<BoneSegmentEntity> pendingName_;  // the entity a kept move of an unnamed piece adds
};

}  // namespace calvaria::interaction
