#pragma once
// Draws a cut path on the bone: points clicked along the line the saw or burr is to follow. A click
// back on the first point closes the path (a bone flap) and finishes it; finishing (Enter) leaves it
// open. The path becomes a cut_path entity of the plan, one undo step; the cut tool then cuts along it.

#include <optional>
#include <vector>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

// A click this close to the first point (mm) closes the path.
inline constexpr double kClosePathDistanceMm = 3.0;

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

 private:
  std::optional<std::string> addPath(bool closed, ToolContext& context);

  LayerMask layers_;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace calvaria::interaction
