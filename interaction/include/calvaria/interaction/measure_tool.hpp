#pragma once
// Measures on the bone: the distance between two clicked points, the distance from a clicked point
// to the nearest reference point of the plan (a landmark such as nasion), or the angle at the
// second of three clicked points. Each finished measurement becomes a measurement entity of the
// plan (one undo step), shown as a line and a label in mm or degrees.

#include <vector>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

class MeasureTool : public Tool {
 public:
  explicit MeasureTool(MeasurementKind kind, LayerMask layers = layer::kBone);
  std::string_view name() const override { return "measure"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;
  MeasurementKind kind() const { return kind_; }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  CollectedPoints collectedPoints(const ToolContext&) const override { return {points_, true}; }

 private:
  MeasurementKind kind_;
  LayerMask layers_;
  std::vector<Eigen::Vector3d> points_;
};

// "12.3 mm", "to Nasion 54.0 mm" or "47.5 deg": what the viewer writes beside a measurement.
std::string measurementText(const MeasurementEntity& measurement, const Plan& plan);

}  // namespace calvaria::interaction
