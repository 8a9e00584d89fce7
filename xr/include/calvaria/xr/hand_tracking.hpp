#pragma once
// Bare hands (XR_EXT_hand_tracking, where the runtime has it), so that no controller is needed: each
// hand's 26 joints at the frame's predicted time, and the controller's part they play. The palm
// points the ray (as a controller's aim, along the fingers), a pinch of thumb and index is select
// (the trigger), a closed hand is grab (the squeeze), and the left hand's pinch is the menu button.

#include <array>
#include <optional>

#include <openxr/openxr.h>

#include <glm/vec3.hpp>

#include "calvaria/xr/controller_actions.hpp"

namespace calvaria::xr {

// Thumb and index tips closer than this pinch; they must part further than the second to let go.
inline constexpr float kPinchMetres = 0.015f, kPinchReleaseMetres = 0.025f;
// The middle, ring and little fingertips this near the palm, on average, make a fist.
inline constexpr float kFistMetres = 0.05f;

class HandTracking {
 public:
  HandTracking(XrInstance instance, XrSession session);
  ~HandTracking();
  HandTracking(const HandTracking&) = delete;
  HandTracking& operator=(const HandTracking&) = delete;

  // The joints of both hands in `room` at `displayTime`.
  void locate(XrSpace room, XrTime displayTime);
  // Each hand whose controller is not tracked takes the tracked hand's place in `hands`.
  void standIn(std::array<HandState, 2>& hands);
  // The joints of a tracked hand, in the room (metres).
  const std::optional<std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT>>& joints(Hand hand) const { return joints_[static_cast<int>(hand)]; }

 private:
  PFN_xrCreateHandTrackerEXT create_ = nullptr;
  PFN_xrDestroyHandTrackerEXT destroy_ = nullptr;
  PFN_xrLocateHandJointsEXT locateJoints_ = nullptr;
  std::array<XrHandTrackerEXT, 2> trackers_{};
  std::array<std::optional<std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT>>, 2> joints_;
  std::array<glm::mat4, 2> stageFromPalm_{};
  std::array<bool, 2> pinching_{};
};

}  // namespace calvaria::xr
