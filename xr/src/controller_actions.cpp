#include "calvaria/xr/controller_actions.hpp"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/xr/world_placement.hpp"
#include "calvaria/xr/xr_error.hpp"

namespace calvaria::xr {
namespace {

struct ActionSpec {
  const char* name;
  const char* localized;
  XrActionType type;
};
constexpr ActionSpec kActions[] = {
    {"aim", "Aim", XR_ACTION_TYPE_POSE_INPUT},         {"grip", "Grip", XR_ACTION_TYPE_POSE_INPUT},
    {"select", "Select", XR_ACTION_TYPE_BOOLEAN_INPUT}, {"grab", "Grab", XR_ACTION_TYPE_BOOLEAN_INPUT},
    {"menu", "Menu", XR_ACTION_TYPE_BOOLEAN_INPUT},     {"primary", "Primary button", XR_ACTION_TYPE_BOOLEAN_INPUT},
    {"secondary", "Secondary button", XR_ACTION_TYPE_BOOLEAN_INPUT}, {"thumbstick", "Thumbstick", XR_ACTION_TYPE_VECTOR2F_INPUT},
    {"haptic", "Haptic pulse", XR_ACTION_TYPE_VIBRATION_OUTPUT},
};

// Both hands' path for a component: "input/trigger/value" -> left and right.
std::vector<std::string> bothHands(const std::string& component) {
  return {"/user/hand/left/" + component, "/user/hand/right/" + component};
}
std::vector<std::string> leftHand(const std::string& component) { return {"/user/hand/left/" + component}; }
std::vector<std::string> rightHand(const std::string& component) { return {"/user/hand/right/" + component}; }
std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

const BindingTable& defaultBindings() {
  static const BindingTable table = [] {
    const auto poses = [](std::map<std::string, std::vector<std::string>> actions) {
      actions["aim"] = bothHands("input/aim/pose");
      actions["grip"] = bothHands("input/grip/pose");
      actions["haptic"] = bothHands("output/haptic");
      return actions;
    };
    BindingTable made;
    made["/interaction_profiles/khr/simple_controller"] = poses({{"select", bothHands("input/select/click")}, {"menu", bothHands("input/menu/click")}});
    made["/interaction_profiles/oculus/touch_controller"] =
        poses({{"select", bothHands("input/trigger/value")},
               {"grab", bothHands("input/squeeze/value")},
               {"menu", leftHand("input/menu/click")},
               {"primary", join(leftHand("input/x/click"), rightHand("input/a/click"))},
               {"secondary", join(leftHand("input/y/click"), rightHand("input/b/click"))},
               {"thumbstick", bothHands("input/thumbstick")}});
    made["/interaction_profiles/valve/index_controller"] = poses({{"select", bothHands("input/trigger/click")},
                                                                  {"grab", bothHands("input/squeeze/value")},
                                                                  {"menu", leftHand("input/thumbstick/click")},
                                                                  {"primary", bothHands("input/a/click")},
                                                                  {"secondary", bothHands("input/b/click")},
                                                                  {"thumbstick", bothHands("input/thumbstick")}});
    made["/interaction_profiles/htc/vive_controller"] = poses({{"select", bothHands("input/trigger/click")},
                                                              {"grab", bothHands("input/squeeze/click")},
                                                              {"menu", bothHands("input/menu/click")},
                                                              {"primary", bothHands("input/trackpad/click")},
                                                              {"thumbstick", bothHands("input/trackpad")}});
    made["/interaction_profiles/microsoft/motion_controller"] = poses({{"select", bothHands("input/trigger/value")},
                                                                      {"grab", bothHands("input/squeeze/click")},
                                                                      {"menu", bothHands("input/menu/click")},
                                                                      {"primary", bothHands("input/trackpad/click")},
                                                                      {"thumbstick", bothHands("input/thumbstick")}});
    return made;
  }();
  return table;
}

BindingTable bindingsWithFile(const std::filesystem::path& file) {
  BindingTable table = defaultBindings();
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open the bindings file");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw Error(file.string() + ": not a JSON file");
  }
  if (!json.is_object()) throw Error(file.string() + ": expected an object of interaction profiles");
  for (const auto& [profile, actions] : json.items()) {
    if (!actions.is_object()) throw Error(file.string() + ": " + profile + ": expected an object of actions");
    for (const auto& [name, paths] : actions.items()) {
      const bool known = std::any_of(std::begin(kActions), std::end(kActions), [&](const ActionSpec& a) { return name == a.name; });
      if (!known) throw Error(file.string() + ": " + profile + ": unknown action '" + name + "' (aim, grip, select, grab, menu, primary, secondary, thumbstick, haptic)");
      if (!paths.is_array()) throw Error(file.string() + ": " + profile + ": " + name + ": expected a list of binding paths");
      std::vector<std::string>& bound = table[profile][name];
      bound.clear();
      for (const nlohmann::json& path : paths) {
        if (!path.is_string()) throw Error(file.string() + ": " + profile + ": " + name + ": a binding path is not a string");
        bound.push_back(path.get<std::string>());
      }
    }
  }
  return table;
}

ControllerActions::ControllerActions(XrInstance instance, XrSession session, const BindingTable& bindings)
    : instance_(instance), session_(session) {
  XrActionSetCreateInfo setInfo{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::snprintf(setInfo.actionSetName, sizeof(setInfo.actionSetName), "planning");
  std::snprintf(setInfo.localizedActionSetName, sizeof(setInfo.localizedActionSetName), "Planning");
  CALVARIA_XR(xrCreateActionSet(instance_, &setInfo, &set_));
  CALVARIA_XR(xrStringToPath(instance_, "/user/hand/left", &handPaths_[0]));
  CALVARIA_XR(xrStringToPath(instance_, "/user/hand/right", &handPaths_[1]));
  for (const ActionSpec& spec : kActions) {
    XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
    std::snprintf(info.actionName, sizeof(info.actionName), "%s", spec.name);
    std::snprintf(info.localizedActionName, sizeof(info.localizedActionName), "%s", spec.localized);
    info.actionType = spec.type;
    info.countSubactionPaths = 2;
    info.subactionPaths = handPaths_.data();
    CALVARIA_XR(xrCreateAction(set_, &info, &actions_[spec.name]));
  }
  for (const auto& [profile, actions] : bindings) {
    XrPath profilePath = XR_NULL_PATH;
    CALVARIA_XR(xrStringToPath(instance_, profile.c_str(), &profilePath));
    std::vector<XrActionSuggestedBinding> suggested;
    for (const auto& [name, paths] : actions)
      for (const std::string& path : paths) {
        XrPath binding = XR_NULL_PATH;
        const XrResult made = xrStringToPath(instance_, path.c_str(), &binding);
        if (XR_FAILED(made)) throw Error("binding " + path + " of " + name + " (" + profile + "): not an OpenXR path");
        suggested.push_back({action(name), binding});
      }
    XrInteractionProfileSuggestedBinding info{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
    info.interactionProfile = profilePath;
    info.countSuggestedBindings = static_cast<std::uint32_t>(suggested.size());
    info.suggestedBindings = suggested.data();
    const XrResult result = xrSuggestInteractionProfileBindings(instance_, &info);
    // A runtime may not know every profile; a known one that refuses a path is the bindings' fault.
    if (result == XR_ERROR_PATH_UNSUPPORTED && defaultBindings().count(profile) && bindings.at(profile) == defaultBindings().at(profile))
      continue;
    if (XR_FAILED(result)) throw Error("the runtime refused the bindings for " + profile + " (" + resultName(result) + ")");
  }
  XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  attach.countActionSets = 1;
  attach.actionSets = &set_;
  CALVARIA_XR(xrAttachSessionActionSets(session_, &attach));
  for (int hand = 0; hand < 2; ++hand) {
    XrActionSpaceCreateInfo space{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    space.subactionPath = handPaths_[hand];
    space.poseInActionSpace.orientation.w = 1.0f;
    space.action = action("aim");
    CALVARIA_XR(xrCreateActionSpace(session_, &space, &aimSpaces_[hand]));
    space.action = action("grip");
    CALVARIA_XR(xrCreateActionSpace(session_, &space, &gripSpaces_[hand]));
  }
}

ControllerActions::~ControllerActions() {
  for (XrSpace space : aimSpaces_) if (space) xrDestroySpace(space);
  for (XrSpace space : gripSpaces_) if (space) xrDestroySpace(space);
  if (set_) xrDestroyActionSet(set_);
}

void ControllerActions::sync(XrSpace room, XrTime displayTime) {
  XrActiveActionSet active{set_, XR_NULL_PATH};
  XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  const XrResult synced = xrSyncActions(session_, &sync);
  CALVARIA_XR(synced);
  for (int hand = 0; hand < 2; ++hand) {
    HandState& state = hands_[hand];
    state = HandState{};
    if (synced == XR_SESSION_NOT_FOCUSED) continue;  // another application has the input
    const auto pressed = [&](const char* name) {
      XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
      get.action = action(name);
      get.subactionPath = handPaths_[hand];
      XrActionStateBoolean value{XR_TYPE_ACTION_STATE_BOOLEAN};
      CALVARIA_XR(xrGetActionStateBoolean(session_, &get, &value));
      return value.isActive && value.currentState;
    };
    state.select = pressed("select");
    state.grab = pressed("grab");
    state.menu = pressed("menu");
    state.primary = pressed("primary");
    state.secondary = pressed("secondary");
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = action("thumbstick");
    get.subactionPath = handPaths_[hand];
    XrActionStateVector2f stick{XR_TYPE_ACTION_STATE_VECTOR2F};
    CALVARIA_XR(xrGetActionStateVector2f(session_, &get, &stick));
    if (stick.isActive) state.thumbstick = {stick.currentState.x, stick.currentState.y};
    const auto locate = [&](XrSpace space, glm::mat4& pose) {
      XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
      CALVARIA_XR(xrLocateSpace(space, room, displayTime, &location));
      const XrSpaceLocationFlags needed = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
      if ((location.locationFlags & needed) != needed) return false;
      pose = toGlm(location.pose);
      return true;
    };
    state.aimTracked = locate(aimSpaces_[hand], state.stageFromAim);
    state.gripTracked = locate(gripSpaces_[hand], state.stageFromGrip);
  }
}

void ControllerActions::pulse(Hand hand, float amplitude, XrDuration duration) {
  XrHapticActionInfo info{XR_TYPE_HAPTIC_ACTION_INFO};
  info.action = action("haptic");
  info.subactionPath = handPaths_[static_cast<int>(hand)];
  XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
  vibration.amplitude = amplitude;
  vibration.duration = duration;
  vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
  CALVARIA_XR(xrApplyHapticFeedback(session_, &info, reinterpret_cast<const XrHapticBaseHeader*>(&vibration)));
}

}  // namespace calvaria::xr
