#pragma once
// Holding a bone segment in the hand (the headset's grip): the hand closed on a segment, or pointing
// at one, takes it at that point; while held the segment follows the hand rigidly in six degrees of
// freedom, its displacement snapped (1 mm of the held point, 1 degree of the turn; `free` follows the
// hand exactly), and opening the hand keeps the move as one undo step, as the desktop's move tool
// does. A piece no bone_segment entity names yet is named by the same step.

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

// How far from the bone a closed hand still takes it.
inline constexpr double kGrabReachMillimetres = 30.0;

class HandGrab {
 public:
  // The hand closes: `hand` is its pose (world mm), the aim ray where it points. True when it took a
  // segment (and selected it).
  bool close(const Eigen::Isometry3d& hand, const Eigen::Vector3d& aimOrigin, const Eigen::Vector3d& aimDirection, ToolContext& context);
  // The held segment follows the hand. True when the snapped move stepped this frame (a haptic tick).
  bool follow(const Eigen::Isometry3d& hand, ToolContext& context, bool free = false);
  // The hand opens: the move is kept (one undo step), or nothing changes if it did not move.
  void open(ToolContext& context);
  // The move is dropped and the segment goes back.
  void cancel(ToolContext& context);

  void setSnap(const MoveSnap& snap) { snap_ = snap; }
  bool holding() const { return held_.has_value(); }
  // While holding: how far the held point moved and the segment turned since the hand closed.
  std::optional<SegmentDisplacement> displacement() const;
  // While holding: the held point where it is now (world mm), for the read-out beside it.
  std::optional<Eigen::Vector3d> heldPoint() const;
  const std::string& status() const { return status_; }

 private:
  struct Held {
    SegmentDrag drag;
    Eigen::Isometry3d handAtClose;
    Eigen::Vector3d point;  // world, where the hand took it
    Eigen::Vector3d snappedShift = Eigen::Vector3d::Zero();
    double snappedDegrees = 0.0;
  };
  MoveSnap snap_;
  std::optional<Held> held_;
  std::string status_;
};

}  // namespace calvaria::interaction
