#pragma once
// What every tool reacts to: a ray in the world (mm, LPS) with buttons. The desktop makes one from
// the mouse and the camera, the headset from a controller's aim pose; a tool never knows which.

#include <Eigen/Core>
#include <cstdint>

namespace calvaria::interaction {

enum class PointerAction { Hover, Press, Drag, Release };
enum class PointerSource { Mouse, LeftHand, RightHand };

namespace button {
inline constexpr std::uint32_t kPrimary = 1u << 0;    // left mouse button, trigger
inline constexpr std::uint32_t kSecondary = 1u << 1;  // right mouse button, squeeze
inline constexpr std::uint32_t kMiddle = 1u << 2;
}  // namespace button

namespace modifier {
inline constexpr std::uint32_t kShift = 1u << 0;
inline constexpr std::uint32_t kControl = 1u << 1;
inline constexpr std::uint32_t kAlt = 1u << 2;
}  // namespace modifier

struct PointerEvent {
  PointerAction action = PointerAction::Hover;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();     // world, mm
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  // world, need not be unit length
  std::uint32_t buttons = 0;    // held (for Press: the one pressed; for Release: the one let go)
  std::uint32_t modifiers = 0;
  PointerSource source = PointerSource::Mouse;
};

}  // namespace calvaria::interaction
