#pragma once
// Draws a cut path on the bone: points clicked along the line the saw or burr is to follow. A click
// back on the first point closes the path (a bone flap) and finishes it; finishing (Enter) leaves it
// open. The path becomes a cut_path entity of the plan, one undo step; the cut tool then cuts along it.
// Before a new path is begun, the plan's paths are edited with the same tool (a plate's outline is a
// closed path): a press on one of their points drags it along the bone, Ctrl+click deletes it, and
// Shift+click beside a stretch of a path puts a point there; each edit one undo step.

#include <optional>
#include <vector>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

// A click this close to the first point (mm) closes the path.
inline constexpr double kClosePathDistanceMm = 3.0;
// A press this close to a point of a path (or, with Shift, to a stretch of it) edits that path.
inline constexpr double kGrabPathPointMm = 3.0;

class CutPathTool : public Tool {
 public:
  explicit CutPathTool(LayerMask layers = layer::kBone);
  std::string_view name() const override { return "cut path"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;
  // Adds the open path drawn so far (at least two points). Returns the new entity's id, or nullopt
  // (the status says why).
  std::optional<std::string> finish(ToolContext& context) override;
  CollectedPoints collectedPoints(const ToolContext&) const override { return {points_, true}; }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  bool dragging() const { return grabbed_.has_value(); }

 private:
  std::optional<std::string> addPath(bool closed, ToolContext& context);
  // A press on the plan's paths: true when it edited one (or began a drag).
  bool editPath(const PointerEvent& event, const Eigen::Vector3d& at, ToolContext& context);

  struct GrabbedPoint {
    std::string path;
    std::size_t index = 0;
    bool moved = false;
  };
  LayerMask layers_;
  std::vector<Eigen::Vector3d> points_;
  std::optional<GrabbedPoint> grabbed_;
};

}  // namespace calvaria::interaction
