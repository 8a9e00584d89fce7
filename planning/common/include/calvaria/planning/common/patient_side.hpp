#pragma once
// The patient's six directions in the planning frame (LPS: x to the left, y to the back, z up), by
// the names surgeons give them: "the overlap smaller toward inferior", "seen from the left".

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

namespace calvaria {

enum class PatientSide { Left, Right, Anterior, Posterior, Superior, Inferior };

inline constexpr std::array<PatientSide, 6> kPatientSides = {PatientSide::Left,      PatientSide::Right,    PatientSide::Anterior,
                                                             PatientSide::Posterior, PatientSide::Superior, PatientSide::Inferior};

inline Eigen::Vector3d patientDirection(PatientSide side) {
  switch (side) {
    case PatientSide::Left: return Eigen::Vector3d::UnitX();
    case PatientSide::Right: return -Eigen::Vector3d::UnitX();
    case PatientSide::Anterior: return -Eigen::Vector3d::UnitY();
    case PatientSide::Posterior: return Eigen::Vector3d::UnitY();
    case PatientSide::Superior: return Eigen::Vector3d::UnitZ();
    case PatientSide::Inferior: return -Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::Zero();
}

inline const char* patientSideName(PatientSide side) {
  switch (side) {
    case PatientSide::Left: return "left";
    case PatientSide::Right: return "right";
    case PatientSide::Anterior: return "anterior";
    case PatientSide::Posterior: return "posterior";
    case PatientSide::Superior: return "superior";
    case PatientSide::Inferior: return "inferior";
  }
  return "";
}

inline std::optional<PatientSide> patientSideNamed(std::string_view name) {
  for (const PatientSide side : kPatientSides)
    if (name == patientSideName(side)) return side;
  return std::nullopt;
}

}  // namespace calvaria
