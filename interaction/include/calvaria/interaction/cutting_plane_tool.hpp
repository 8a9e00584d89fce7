#pragma once
// Draws a cutting plane on the bone: by three points clicked on the surface (the plane through them),
// or, as the template paper does, by a sequence of points along the intended cut from which the plane
// perpendicular to the bone is fitted when the user finishes (Enter, or the trigger held). The plane
// becomes a cutting_plane entity of the plan, one undo step.

#include <optional>
#include <vector>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

enum class CuttingPlaneMethod { ThreePoints, PerpendicularToBone };

class CuttingPlaneTool : public Tool {
 public:
  explicit CuttingPlaneTool(CuttingPlaneMethod method = CuttingPlaneMethod::ThreePoints, LayerMask layers = layer::kBone);

  std::string_view name() const override { return "cutting plane"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;
  // Fits and adds the plane from the points so far (PerpendicularToBone; at least two points).
  // Returns the new entity's id, or nullopt (the status says why).
  std::optional<std::string> finish(ToolContext& context) override;
  CollectedPoints collectedPoints(const ToolContext&) const override { return {points_, false}; }

  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  CuttingPlaneMethod method() const { return method_; }

 private:
  std::optional<std::string> addPlane(const Plane& plane, ToolContext& context);

  CuttingPlaneMethod method_;
  LayerMask layers_;
  std::vector<Eigen::Vector3d> points_, normals_;
};

}  // namespace calvaria::interaction
