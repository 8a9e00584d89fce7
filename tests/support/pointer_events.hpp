#pragma once
// Pointer events for the tool tests: what a mouse or a controller would send.

#include <cstdint>

#include "calvaria/interaction/pointer_event.hpp"

namespace calvaria::testing {

// A ray from `origin` along `direction` with the primary button down (up for a hover).
inline interaction::PointerEvent pointer(interaction::PointerAction action, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                         std::uint32_t modifiers = 0) {
  interaction::PointerEvent event;
  event.action = action;
  event.origin = origin;
  event.direction = direction;
  event.buttons = action == interaction::PointerAction::Hover ? 0 : interaction::button::kPrimary;
  event.modifiers = modifiers;
  return event;
}

}  // namespace calvaria::testing
