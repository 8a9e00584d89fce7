#pragma once
// The controllers as OpenXR actions, per hand: the aim and grip poses, select (the trigger), grab
// (the squeeze), the menu button, the primary and secondary buttons (A/X, B/Y), the thumbstick, and
// haptic pulses. Bindings are suggested for the Khronos simple controller, Oculus Touch, Valve
// Index, HTC Vive and Microsoft motion controllers; a JSON file can rebind any action of a profile:
//   { "/interaction_profiles/oculus/touch_controller": { "menu": ["/user/hand/right/input/b/click"] } }

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <openxr/openxr.h>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

namespace calvaria::xr {

enum class Hand { Left = 0, Right = 1 };

// One hand at the frame's predicted display time, in the room's space (metres).
struct HandState {
  bool aimTracked = false, gripTracked = false;
  glm::mat4 stageFromAim{1.0f}, stageFromGrip{1.0f};  // the aim pose points along its -z
  bool select = false, grab = false, menu = false, primary = false, secondary = false;
  glm::vec2 thumbstick{0.0f};
};

// Action name -> binding paths, per interaction profile.
using BindingTable = std::map<std::string, std::map<std::string, std::vector<std::string>>>;
const BindingTable& defaultBindings();
// The defaults with a rebinding file's entries in place of theirs; throws calvaria::Error naming the
// file and the problem (not JSON, an unknown action, a path that is not a string).
BindingTable bindingsWithFile(const std::filesystem::path& file);

class ControllerActions {
 public:
  // Suggests `bindings` (profiles the runtime does not know are skipped) and attaches the actions.
  ControllerActions(XrInstance instance, XrSession session, const BindingTable& bindings = defaultBindings());
  ~ControllerActions();
  ControllerActions(const ControllerActions&) = delete;
  ControllerActions& operator=(const ControllerActions&) = delete;

  // xrSyncActions, then each hand's buttons and its poses located in `room` at `displayTime`.
  void sync(XrSpace room, XrTime displayTime);
  const HandState& hand(Hand hand) const { return hands_[static_cast<int>(hand)]; }
  // A haptic pulse on that hand's controller.
  void pulse(Hand hand, float amplitude, XrDuration duration);

 private:
  XrAction action(const std::string& name) const { return actions_.at(name); }

  XrInstance instance_;
  XrSession session_;
  XrActionSet set_ = XR_NULL_HANDLE;
  std::map<std::string, XrAction> actions_;
  std::array<XrPath, 2> handPaths_{};
  std::array<XrSpace, 2> aimSpaces_{}, gripSpaces_{};
  std::array<HandState, 2> hands_{};
};

}  // namespace calvaria::xr
