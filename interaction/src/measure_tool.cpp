#include "calvaria/interaction/measure_tool.hpp"

#include <fmt/format.h>

#include <limits>

namespace calvaria::interaction {
namespace {

std::size_t pointsNeeded(MeasurementKind kind) {
  return kind == MeasurementKind::Distance ? 2 : kind == MeasurementKind::Angle ? 3 : 1;
}

const char* wanted(MeasurementKind kind) {
  return kind == MeasurementKind::Distance ? "click two points to measure between"
         : kind == MeasurementKind::Angle  ? "click three points: the angle is at the second"
                                           : "click a point to measure to the nearest reference point";
}

}  // namespace

MeasureTool::MeasureTool(MeasurementKind kind, LayerMask layers) : kind_(kind), layers_(layers) { status_ = wanted(kind_); }

void MeasureTool::handle(const PointerEvent& event, ToolContext& context) {
  const std::optional<PickResult> hit = clickedOn(event, context, layers_);
  if (!hit) return;
  MeasurementEntity measurement;
  measurement.kind = kind_;
  if (kind_ == MeasurementKind::ToReference) {
    // The nearest landmark of the plan.
    double nearest = std::numeric_limits<double>::infinity();
    for (const Entity& entity : context.history.plan().entities)
      if (const auto* point = std::get_if<ReferencePoint>(&entity); point && (point->position - hit->position).norm() < nearest)
        nearest = (point->position - hit->position).norm(), measurement.reference = point->id;
    if (measurement.reference.empty()) {
      status_ = "the plan has no reference point to measure to";
      return;
    }
  }
  points_.push_back(hit->position);
  if (points_.size() < pointsNeeded(kind_)) {
    status_ = fmt::format("{} of {} points", points_.size(), pointsNeeded(kind_));
    return;
  }
  measurement.points = points_;
  points_.clear();
  context.history.apply("measure", [&](Plan& plan) {
    measurement.id = plan.newEntityId("measurement");
    plan.entities.push_back(measurement);
  });
  status_ = measurement.id + ": " + measurementText(measurement, context.history.plan());
}

void MeasureTool::cancel(ToolContext&) {
  points_.clear();
  status_ = wanted(kind_);
}

std::string measurementText(const MeasurementEntity& measurement, const Plan& plan) {
  // The labels font has no degree sign.
  if (measurement.kind == MeasurementKind::Angle) return fmt::format("{:.1f} deg", measurementValue(measurement));
  if (measurement.kind == MeasurementKind::Distance) return fmt::format("{:.1f} mm", measurementValue(measurement));
  const Entity* entity = plan.findEntity(measurement.reference);
  const auto* reference = entity ? std::get_if<ReferencePoint>(entity) : nullptr;
  if (!reference) return "reference point missing";
  return fmt::format("to {} {:.1f} mm", reference->name.empty() ? reference->id : reference->name,
                     measurementValue(measurement, reference->position));
}

}  // namespace calvaria::interaction
