#pragma once
// Moves a bone segment with the pointer. A press on a segment selects it and grabs it at the picked
// point (the pivot) with the chosen constraint; the selected segment then shows the gizmo at its
// pivot, and a press on one of the gizmo's arrows translates along that axis, on one of its rings
// rotates about it, through the pivot. Moves go in snap steps (1 mm, 1°; Shift drags freely) and
// a release keeps the move as one undo step; a piece no bone_segment entity names yet is named by
// its first move, in the same step. Numbers typed in the panel move it the same way
// (moveSegment). The plan's bone_segment pose and the scene index move together, so that what the
// pointer meets is always what is drawn.

#include <optional>

#include "calvaria/interaction/gizmo_handle.hpp"
#include "calvaria/interaction/segment_drag.hpp"
#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

struct MoveSnap {
  double millimetres = 1.0;  // 0: no snapping
  double degrees = 1.0;
};

// How far a segment is from where the cut left it.
struct SegmentDisplacement {
  double millimetres = 0.0;  // of the pivot (or the grabbed point)
  double degrees = 0.0;      // of the rotation
};
SegmentDisplacement displacementOf(const Eigen::Isometry3d& pose, const Eigen::Vector3d& pointOnObject);

// Whether an index object is a bone segment (named, or a piece of an osteotomy the move names).
bool isSegment(ObjectId object, const ToolContext& context);

// Moves the segment an index object shows by `move` (a rigid motion of the world) as one step
// ("move <segment>", the plan and the index together), naming the piece in that step when no entity
// names it yet. Returns the segment's id; nullopt when the object is no segment.
std::optional<std::string> moveSegment(ToolContext& context, ObjectId object, const Eigen::Isometry3d& move);

// The id of the bone_segment entity an index object shows; a piece no entity names yet is named in
// `plan` (the plan a history step is editing, before anything else in that step takes an id) as its
// first move would name it. nullopt: the object is no segment. After the step, the object shows the
// entity: context.entityOfObject says so.
std::optional<std::string> nameSegmentIn(Plan& plan, ObjectId object, ToolContext& context);

// The bone_segment entity an index object shows; for a piece no entity names yet, the one its first
// move adds (with the id the plan hands out next), and `unnamed` set. nullopt: no segment.
std::optional<BoneSegmentEntity> segmentShownBy(ObjectId object, const ToolContext& context, bool& unnamed);
// Puts the segment at `pose` in `plan`, adding `naming` first when the plan does not have it yet.
void placeSegment(Plan& plan, const std::string& id, const Eigen::Isometry3d& pose, const std::optional<BoneSegmentEntity>& naming);

// A typed move: rotations by the given degrees about the x, then y, then z axis through `pivot`,
// then a translation (mm along x, y, z).
Eigen::Isometry3d typedMove(const Eigen::Vector3d& translationMm, const Eigen::Vector3d& rotationDegrees, const Eigen::Vector3d& pivot);

class MoveSegmentTool : public Tool {
 public:
  MoveSegmentTool();

  std::string_view name() const override { return "move segment"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;

  // What a press on the segment itself (not on a gizmo handle) does: translate along, or rotate
  // about, a world axis.
  void setConstraint(MoveMode mode, const Eigen::Vector3d& axis);
  void setSnap(const MoveSnap& snap) { snap_ = snap; }
  // The gizmo's arrow length in mm (the viewer keeps it a fixed share of the view).
  void setGizmoSize(double millimetres) override { gizmoSize_ = millimetres; }

  bool grabbing() const { return grab_.has_value(); }
  // While grabbing: the segment's displacement from its original position.
  std::optional<SegmentDisplacement> displacement() const;
  // The gizmo at the selected segment's pivot; nullopt when no segment is selected. Its bright axis
  // is the handle dragged, or else the one under the pointer.
  std::optional<render::Gizmo> gizmo(const ToolContext& context) const override;
  bool takesObjects() const override { return true; }
  // While it waits: where the selected segment is against where the cut left it.
  std::string statusLine(const ToolContext& context) const override;

 private:
  struct Grab {
    SegmentDrag drag;
    Eigen::Vector3d pivot;                // world, where the segment was grabbed
    Eigen::Vector3d pivotUnmoved;         // the same point of the segment before any move
    double startParameter = 0.0;          // along the axis (translate) or angle (rotate) at the press
  };
  void startGrab(const PointerEvent& event, ToolContext& context, ObjectId object, const Eigen::Vector3d& pivot);
  std::optional<double> parameterOf(const PointerEvent& event, const Grab& grab) const;
  int activeAxis() const;

  MoveMode mode_ = MoveMode::Translate;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d referenceDirection_ = Eigen::Vector3d::UnitY();  // rotate: where angle 0 points
  MoveSnap snap_;
  double gizmoSize_ = 30.0;
  std::optional<GizmoHandle> hovered_;
  std::optional<Grab> grab_;
};

}  // namespace calvaria::interaction
