#pragma once
// Moves a bone segment with the pointer: press on the segment to grab it at the picked point (the
// pivot), drag to translate it along an axis or rotate it about an axis through the pivot (the
// gizmo's handles choose which), in snap steps (1 mm, 1°; Shift drags freely), release to keep the
// move as one undo step; a piece no bone_segment entity names yet is named by its first move, in
// the same step. The plan's bone_segment pose and the scene index move together, so that
// what the pointer meets is always what is drawn.

#include <optional>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

enum class MoveMode { Translate, Rotate };

struct MoveSnap {
  double millimetres = 1.0;  // 0: no snapping
  double degrees = 1.0;
};

// How far a segment is from where the cut left it.
struct SegmentDisplacement {
  double millimetres = 0.0;  // of the grabbed point
  double degrees = 0.0;      // of the rotation
};

class MoveSegmentTool : public Tool {
 public:
  MoveSegmentTool();

  std::string_view name() const override { return "move segment"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;

  // The gizmo's handle: translate along, or rotate about, a world axis.
  void setConstraint(MoveMode mode, const Eigen::Vector3d& axis);
  void setSnap(const MoveSnap& snap) { snap_ = snap; }

  bool grabbing() const { return grab_.has_value(); }
  // While grabbing: the segment's displacement from its original position.
  std::optional<SegmentDisplacement> displacement() const;

 private:
  struct Grab {
    ObjectId object = 0;
    std::string segment;                  // bone_segment entity id
    Eigen::Vector3d pivot;                // world, where the segment was grabbed
    Eigen::Vector3d pivotUnmoved;         // the same point of the segment before any move
    Eigen::Isometry3d startPose;          // the segment's pose when grabbed
    Eigen::Isometry3d pose;               // its pose now
    double startParameter = 0.0;          // along the axis (translate) or angle (rotate) at the press
    bool moved = false;                   // a press and release without a drag changes nothing
  };
  std::optional<double> parameterOf(const PointerEvent& event, const Grab& grab) const;

  MoveMode mode_ = MoveMode::Translate;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d referenceDirection_ = Eigen::Vector3d::UnitY();  // rotate: where angle 0 points
  MoveSnap snap_;
  std::optional<Grab> grab_;
  std::optional<BoneSegmentEntity> pendingName_;  // the entity a move of an unnamed piece adds
};

}  // namespace calvaria::interaction
