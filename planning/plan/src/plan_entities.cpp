// What the plan's entities compute of themselves.

#include <cmath>

#include "calvaria/planning/plan/plan_entities.hpp"

namespace calvaria {

Eigen::Isometry3d BoneSegmentEntity::pose() const {
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.linear() = rotation.toRotationMatrix();
  moved.translation() = translation;
  return moved;
}

double measurementValue(const MeasurementEntity& measurement, const Eigen::Vector3d& referencePosition) {
  const auto& p = measurement.points;
  switch (measurement.kind) {
    case MeasurementKind::Distance:
      return (p[1] - p[0]).norm();
    case MeasurementKind::ToReference:
      return (p[0] - referencePosition).norm();
    case MeasurementKind::Angle: {
      const Eigen::Vector3d a = p[0] - p[1], b = p[2] - p[1];
      return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / EIGEN_PI;
    }
  }
  return 0.0;
}

const std::string& entityId(const Entity& entity) {
  return std::visit([](const auto& e) -> const std::string& { return e.id; }, entity);
}

}  // namespace calvaria
