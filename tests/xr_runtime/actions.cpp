// The action system: action sets and actions, suggested bindings checked against the interaction
// profiles, the simulated controllers' profile, input states from the script at each sync, bound
// sources, and haptic pulses (recorded in the report).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "interaction_profiles.hpp"
#include "runtime.hpp"

namespace calvaria::xr_runtime {
namespace {

// The simulated controllers take the first of these the application suggested bindings for.
constexpr const char* kProfilePreference[] = {
    "/interaction_profiles/oculus/touch_controller", "/interaction_profiles/valve/index_controller",
    "/interaction_profiles/htc/vive_controller", "/interaction_profiles/microsoft/motion_controller",
    "/interaction_profiles/khr/simple_controller"};
constexpr const char* kTopLevelPaths[] = {"/user/hand/left", "/user/hand/right", "/user/head", "/user/gamepad", "/user/treadmill"};

bool wellFormedName(const char* name, std::size_t capacity) {
  const std::size_t length = strnlen(name, capacity);
  if (length == 0 || length == capacity) return false;
  return std::all_of(name, name + length, [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.'; });
}

bool isTopLevelPath(const std::string& path) {
  return std::find(std::begin(kTopLevelPaths), std::end(kTopLevelPaths), path) != std::end(kTopLevelPaths);
}

#define CALVARIA_SESSION(handle)                                                         \
  std::lock_guard lock(runtimeLock());                                                   \
  Session* session = live<Session>(reinterpret_cast<std::uint64_t>(handle));            \
  if (!session) return XR_ERROR_HANDLE_INVALID

XRAPI_ATTR XrResult XRAPI_CALL createActionSet(XrInstance instanceHandle, const XrActionSetCreateInfo* info, XrActionSet* set) {
  std::lock_guard lock(runtimeLock());
  Instance* instance = live<Instance>(reinterpret_cast<std::uint64_t>(instanceHandle));
  if (!instance) return XR_ERROR_HANDLE_INVALID;
  if (!info || !set || info->type != XR_TYPE_ACTION_SET_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!wellFormedName(info->actionSetName, XR_MAX_ACTION_SET_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
  if (strnlen(info->localizedActionSetName, XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE) == 0) return XR_ERROR_LOCALIZED_NAME_INVALID;
  for (const ActionSet* other : instance->actionSets) {
    if (other->name == info->actionSetName) return XR_ERROR_NAME_DUPLICATED;
    if (other->localizedName == info->localizedActionSetName) return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
  }
  auto* made = new ActionSet{instance, info->actionSetName, info->localizedActionSetName, info->priority, {}, false};
  instance->actionSets.push_back(made);
  *set = reinterpret_cast<XrActionSet>(track(made));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL destroyActionSet(XrActionSet handle) {
  std::lock_guard lock(runtimeLock());
  ActionSet* set = live<ActionSet>(reinterpret_cast<std::uint64_t>(handle));
  if (!set) return XR_ERROR_HANDLE_INVALID;
  destroyActionSetObjects(set);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL createAction(XrActionSet setHandle, const XrActionCreateInfo* info, XrAction* action) {
  std::lock_guard lock(runtimeLock());
  ActionSet* set = live<ActionSet>(reinterpret_cast<std::uint64_t>(setHandle));
  if (!set) return XR_ERROR_HANDLE_INVALID;
  if (!info || !action || info->type != XR_TYPE_ACTION_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  if (!wellFormedName(info->actionName, XR_MAX_ACTION_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
  if (strnlen(info->localizedActionName, XR_MAX_LOCALIZED_ACTION_NAME_SIZE) == 0) return XR_ERROR_LOCALIZED_NAME_INVALID;
  switch (info->actionType) {
    case XR_ACTION_TYPE_BOOLEAN_INPUT: case XR_ACTION_TYPE_FLOAT_INPUT: case XR_ACTION_TYPE_VECTOR2F_INPUT:
    case XR_ACTION_TYPE_POSE_INPUT: case XR_ACTION_TYPE_VIBRATION_OUTPUT: break;
    default: return XR_ERROR_VALIDATION_FAILURE;
  }
  for (const Action* other : set->actions) {
    if (other->name == info->actionName) return XR_ERROR_NAME_DUPLICATED;
    if (other->localizedName == info->localizedActionName) return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
  }
  std::vector<XrPath> subactionPaths;
  for (std::uint32_t k = 0; k < info->countSubactionPaths; ++k) {
    const XrPath path = info->subactionPaths[k];
    if (path == XR_NULL_PATH || path >= set->instance->paths.size()) return XR_ERROR_PATH_INVALID;
    if (!isTopLevelPath(set->instance->pathText(path))) return XR_ERROR_PATH_UNSUPPORTED;
    if (std::find(subactionPaths.begin(), subactionPaths.end(), path) != subactionPaths.end()) return XR_ERROR_PATH_UNSUPPORTED;
    subactionPaths.push_back(path);
  }
  auto* made = new Action{set, info->actionName, info->localizedActionName, info->actionType, subactionPaths};
  set->actions.push_back(made);
  *action = reinterpret_cast<XrAction>(track(made));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL destroyAction(XrAction handle) {
  std::lock_guard lock(runtimeLock());
  Action* action = live<Action>(reinterpret_cast<std::uint64_t>(handle));
  if (!action) return XR_ERROR_HANDLE_INVALID;
  std::erase(action->set->actions, action);
  forget(action);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL suggestInteractionProfileBindings(XrInstance instanceHandle, const XrInteractionProfileSuggestedBinding* info) {
  std::lock_guard lock(runtimeLock());
  Instance* instance = live<Instance>(reinterpret_cast<std::uint64_t>(instanceHandle));
  if (!instance) return XR_ERROR_HANDLE_INVALID;
  if (!info || info->type != XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING || info->countSuggestedBindings == 0)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->interactionProfile == XR_NULL_PATH || info->interactionProfile >= instance->paths.size()) return XR_ERROR_PATH_INVALID;
  const InteractionProfile* profile = findInteractionProfile(instance->pathText(info->interactionProfile));
  if (!profile) return XR_ERROR_PATH_UNSUPPORTED;
  for (const ActionSet* set : instance->actionSets)
    if (set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  std::vector<std::pair<Action*, std::string>> bindings;
  for (std::uint32_t k = 0; k < info->countSuggestedBindings; ++k) {
    const XrActionSuggestedBinding& binding = info->suggestedBindings[k];
    Action* action = live<Action>(reinterpret_cast<std::uint64_t>(binding.action));
    if (!action || action->set->instance != instance) return XR_ERROR_HANDLE_INVALID;
    if (binding.binding == XR_NULL_PATH || binding.binding >= instance->paths.size()) return XR_ERROR_PATH_INVALID;
    const std::string& path = instance->pathText(binding.binding);
    if (!profileHasBinding(*profile, path)) return XR_ERROR_PATH_UNSUPPORTED;
    bindings.emplace_back(action, path);
  }
  instance->suggestedBindings[profile->path] = bindings;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL attachSessionActionSets(XrSession handle, const XrSessionActionSetsAttachInfo* info) {
  CALVARIA_SESSION(handle);
  if (!info || info->type != XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO || info->countActionSets == 0) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->attachedSets.empty()) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  for (std::uint32_t k = 0; k < info->countActionSets; ++k)
    if (!live<ActionSet>(reinterpret_cast<std::uint64_t>(info->actionSets[k]))) return XR_ERROR_HANDLE_INVALID;
  for (std::uint32_t k = 0; k < info->countActionSets; ++k) {
    ActionSet* set = reinterpret_cast<ActionSet*>(info->actionSets[k]);
    set->attached = true;
    session->attachedSets.push_back(set);
  }
  Instance& instance = *session->instance;
  const std::string& wanted = instance.settings.script.profile;
  if (!instance.settings.script.offerControllers) return XR_SUCCESS;  // bare hands: nothing to bind
  if (!wanted.empty() && instance.suggestedBindings.count(wanted)) session->profile = wanted;
  for (const char* candidate : kProfilePreference)
    if (session->profile.empty() && instance.suggestedBindings.count(candidate)) session->profile = candidate;
  instance.report.interactionProfile = session->profile;
  if (!session->profile.empty()) {
    XrEventDataInteractionProfileChanged event{XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED};
    event.session = handle;
    instance.pushEvent(&event, sizeof(event));
  }
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL getCurrentInteractionProfile(XrSession handle, XrPath topLevelPath, XrInteractionProfileState* state) {
  CALVARIA_SESSION(handle);
  if (!state || state->type != XR_TYPE_INTERACTION_PROFILE_STATE) return XR_ERROR_VALIDATION_FAILURE;
  if (session->attachedSets.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  Instance& instance = *session->instance;
  if (topLevelPath == XR_NULL_PATH || topLevelPath >= instance.paths.size()) return XR_ERROR_PATH_INVALID;
  const std::string& path = instance.pathText(topLevelPath);
  if (!isTopLevelPath(path)) return XR_ERROR_PATH_UNSUPPORTED;
  const bool hand = path == "/user/hand/left" || path == "/user/hand/right";
  state->interactionProfile = hand && !session->profile.empty() ? instance.pathOf(session->profile) : XR_NULL_PATH;
  return XR_SUCCESS;
}

// The state of one action (for one subaction path, or all of them) from its bound inputs now.
ActionInput readInput(const Session& session, const Action& action, XrPath subactionPath) {
  ActionInput input;
  const std::vector<std::string> paths = boundPaths(session, action, subactionPath);
  input.active = !paths.empty();
  for (const std::string& path : paths) {
    const std::vector<float> values = inputValues(*session.instance, path, session.inputFrame);
    const float first = values.empty() ? 0.0f : values[0];
    switch (action.type) {
      case XR_ACTION_TYPE_BOOLEAN_INPUT:
        if (first >= 0.5f) input.value[0] = 1.0f;
        break;
      case XR_ACTION_TYPE_FLOAT_INPUT:
        if (std::abs(first) > std::abs(input.value[0])) input.value[0] = first;
        break;
      case XR_ACTION_TYPE_VECTOR2F_INPUT:
        if (values.size() == 2 && std::hypot(values[0], values[1]) > std::hypot(input.value[0], input.value[1]))
          input.value[0] = values[0], input.value[1] = values[1];
        break;
      default: break;
    }
  }
  return input;
}

XRAPI_ATTR XrResult XRAPI_CALL syncActions(XrSession handle, const XrActionsSyncInfo* info) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (!info || info->type != XR_TYPE_ACTIONS_SYNC_INFO) return XR_ERROR_VALIDATION_FAILURE;
  for (std::uint32_t k = 0; k < info->countActiveActionSets; ++k) {
    ActionSet* set = live<ActionSet>(reinterpret_cast<std::uint64_t>(info->activeActionSets[k].actionSet));
    if (!set) return XR_ERROR_HANDLE_INVALID;
    if (std::find(session->attachedSets.begin(), session->attachedSets.end(), set) == session->attachedSets.end())
      return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  }
  const bool focused = session->state == XR_SESSION_STATE_FOCUSED;
  session->inputFrame = static_cast<double>(std::max(0L, session->waitedFrame));
  const XrTime now = displayTimeOf(std::max(0L, session->waitedFrame));
  for (ActionSet* set : session->attachedSets) {
    bool active = false;
    for (std::uint32_t k = 0; k < info->countActiveActionSets; ++k)
      active = active || reinterpret_cast<ActionSet*>(info->activeActionSets[k].actionSet) == set;
    for (const Action* action : set->actions) {
      std::vector<XrPath> subactions{XR_NULL_PATH};
      subactions.insert(subactions.end(), action->subactionPaths.begin(), action->subactionPaths.end());
      for (XrPath subaction : subactions) {
        ActionInput& stored = session->inputs[{action, subaction}];
        ActionInput next = active && focused ? readInput(*session, *action, subaction) : ActionInput{};
        next.changed = next.active && stored.active && (next.value[0] != stored.value[0] || next.value[1] != stored.value[1]);
        next.lastChange = next.changed || next.active != stored.active ? now : stored.lastChange;
        stored = next;
      }
    }
  }
  return focused ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

// The stored state of an action after the last sync, with the checks every getter makes.
XrResult storedInput(const Session& session, const XrActionStateGetInfo* info, XrActionType type, ActionInput& input) {
  if (!info || info->type != XR_TYPE_ACTION_STATE_GET_INFO) return XR_ERROR_VALIDATION_FAILURE;
  const Action* action = live<Action>(reinterpret_cast<std::uint64_t>(info->action));
  if (!action) return XR_ERROR_HANDLE_INVALID;
  if (action->type != type) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (std::find(session.attachedSets.begin(), session.attachedSets.end(), action->set) == session.attachedSets.end())
    return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (info->subactionPath != XR_NULL_PATH &&
      std::find(action->subactionPaths.begin(), action->subactionPaths.end(), info->subactionPath) == action->subactionPaths.end())
    return XR_ERROR_PATH_UNSUPPORTED;
  const auto found = session.inputs.find({action, info->subactionPath});
  input = found == session.inputs.end() ? ActionInput{} : found->second;
  return XR_SUCCESS;
}

// The getters of buttons, triggers and sticks: the checks, then the value and when it changed.
template <class State, class Fill>
XrResult actionState(XrSession handle, const XrActionStateGetInfo* info, State* state, XrStructureType type, XrActionType actionType,
                     const Fill& fill) {
  CALVARIA_SESSION(handle);
  if (!state || state->type != type) return XR_ERROR_VALIDATION_FAILURE;
  ActionInput input;
  if (const XrResult result = storedInput(*session, info, actionType, input); result != XR_SUCCESS) return result;
  fill(input, *state);
  state->changedSinceLastSync = input.changed ? XR_TRUE : XR_FALSE;
  state->lastChangeTime = input.lastChange;
  state->isActive = input.active ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL getActionStateBoolean(XrSession handle, const XrActionStateGetInfo* info, XrActionStateBoolean* state) {
  return actionState(handle, info, state, XR_TYPE_ACTION_STATE_BOOLEAN, XR_ACTION_TYPE_BOOLEAN_INPUT,
                     [](const ActionInput& input, XrActionStateBoolean& out) { out.currentState = input.value[0] >= 0.5f ? XR_TRUE : XR_FALSE; });
}

XRAPI_ATTR XrResult XRAPI_CALL getActionStateFloat(XrSession handle, const XrActionStateGetInfo* info, XrActionStateFloat* state) {
  return actionState(handle, info, state, XR_TYPE_ACTION_STATE_FLOAT, XR_ACTION_TYPE_FLOAT_INPUT,
                     [](const ActionInput& input, XrActionStateFloat& out) { out.currentState = input.value[0]; });
}

XRAPI_ATTR XrResult XRAPI_CALL getActionStateVector2f(XrSession handle, const XrActionStateGetInfo* info, XrActionStateVector2f* state) {
  return actionState(handle, info, state, XR_TYPE_ACTION_STATE_VECTOR2F, XR_ACTION_TYPE_VECTOR2F_INPUT,
                     [](const ActionInput& input, XrActionStateVector2f& out) { out.currentState = {input.value[0], input.value[1]}; });
}

XRAPI_ATTR XrResult XRAPI_CALL getActionStatePose(XrSession handle, const XrActionStateGetInfo* info, XrActionStatePose* state) {
  CALVARIA_SESSION(handle);
  if (!state || state->type != XR_TYPE_ACTION_STATE_POSE) return XR_ERROR_VALIDATION_FAILURE;
  ActionInput input;
  if (const XrResult result = storedInput(*session, info, XR_ACTION_TYPE_POSE_INPUT, input); result != XR_SUCCESS) return result;
  state->isActive = input.active ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateBoundSourcesForAction(XrSession handle, const XrBoundSourcesForActionEnumerateInfo* info,
                                                              uint32_t capacity, uint32_t* count, XrPath* sources) {
  CALVARIA_SESSION(handle);
  if (!info || info->type != XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  const Action* action = live<Action>(reinterpret_cast<std::uint64_t>(info->action));
  if (!action) return XR_ERROR_HANDLE_INVALID;
  if (std::find(session->attachedSets.begin(), session->attachedSets.end(), action->set) == session->attachedSets.end())
    return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  std::vector<XrPath> paths;
  for (const std::string& path : boundPaths(*session, *action, XR_NULL_PATH)) paths.push_back(session->instance->pathOf(path));
  return enumerate(capacity, count, sources, paths);
}

// "Right Hand Oculus Touch Controller Trigger": the parts the application asks for.
XRAPI_ATTR XrResult XRAPI_CALL getInputSourceLocalizedName(XrSession handle, const XrInputSourceLocalizedNameGetInfo* info,
                                                           uint32_t capacity, uint32_t* count, char* buffer) {
  CALVARIA_SESSION(handle);
  if (!info || info->type != XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO || info->whichComponents == 0) return XR_ERROR_VALIDATION_FAILURE;
  Instance& instance = *session->instance;
  if (info->sourcePath == XR_NULL_PATH || info->sourcePath >= instance.paths.size()) return XR_ERROR_PATH_INVALID;
  const std::string& path = instance.pathText(info->sourcePath);
  const InteractionProfile* profile = findInteractionProfile(session->profile);
  if (!profile || !profileHasBinding(*profile, path)) return XR_ERROR_PATH_UNSUPPORTED;
  std::string name;
  const auto add = [&](const std::string& part) { name += (name.empty() ? "" : " ") + part; };
  if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT)
    add(path.rfind("/user/hand/left", 0) == 0 ? "Left Hand" : "Right Hand");
  if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT) add(profile->name);
  if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT) {
    const std::size_t input = path.find("/input/") != std::string::npos ? path.find("/input/") + 7 : path.find("/output/") + 8;
    std::string component = path.substr(input);
    std::replace(component.begin(), component.end(), '/', ' ');
    if (!component.empty()) component[0] = static_cast<char>(std::toupper(component[0]));
    add(component);
  }
  return enumerateString(capacity, count, buffer, name);
}

XRAPI_ATTR XrResult XRAPI_CALL applyHapticFeedback(XrSession handle, const XrHapticActionInfo* info, const XrHapticBaseHeader* feedback) {
  CALVARIA_SESSION(handle);
  if (!info || !feedback || info->type != XR_TYPE_HAPTIC_ACTION_INFO) return XR_ERROR_VALIDATION_FAILURE;
  const Action* action = live<Action>(reinterpret_cast<std::uint64_t>(info->action));
  if (!action) return XR_ERROR_HANDLE_INVALID;
  if (action->type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (std::find(session->attachedSets.begin(), session->attachedSets.end(), action->set) == session->attachedSets.end())
    return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (info->subactionPath != XR_NULL_PATH &&
      std::find(action->subactionPaths.begin(), action->subactionPaths.end(), info->subactionPath) == action->subactionPaths.end())
    return XR_ERROR_PATH_UNSUPPORTED;
  if (feedback->type != XR_TYPE_HAPTIC_VIBRATION) return XR_ERROR_VALIDATION_FAILURE;
  if (session->state != XR_SESSION_STATE_FOCUSED) return XR_SESSION_NOT_FOCUSED;
  const auto& vibration = *reinterpret_cast<const XrHapticVibration*>(feedback);
  session->instance->report.haptics.push_back(
      {session->waitedFrame, action->name,
       info->subactionPath == XR_NULL_PATH ? std::string() : session->instance->pathText(info->subactionPath), vibration.amplitude,
       vibration.duration});
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL stopHapticFeedback(XrSession handle, const XrHapticActionInfo* info) {
  CALVARIA_SESSION(handle);
  if (!info || info->type != XR_TYPE_HAPTIC_ACTION_INFO) return XR_ERROR_VALIDATION_FAILURE;
  const Action* action = live<Action>(reinterpret_cast<std::uint64_t>(info->action));
  if (!action) return XR_ERROR_HANDLE_INVALID;
  if (action->type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
  return session->state == XR_SESSION_STATE_FOCUSED ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

}  // namespace

std::vector<std::string> boundPaths(const Session& session, const Action& action, XrPath subactionPath) {
  std::vector<std::string> paths;
  const auto bindings = session.instance->suggestedBindings.find(session.profile);
  if (bindings == session.instance->suggestedBindings.end()) return paths;
  const std::string prefix = subactionPath == XR_NULL_PATH ? std::string() : session.instance->pathText(subactionPath) + "/";
  for (const auto& [bound, path] : bindings->second)
    if (bound == &action && path.compare(0, prefix.size(), prefix) == 0) paths.push_back(path);
  return paths;
}

void destroyActionSetObjects(ActionSet* set) {
  for (Action* action : set->actions) {
    for (auto& [profile, bindings] : set->instance->suggestedBindings)
      std::erase_if(bindings, [&](const auto& binding) { return binding.first == action; });
    forget(action);
  }
  std::erase(set->instance->actionSets, set);
  for (Session* session : set->instance->sessions) std::erase(session->attachedSets, set);
  forget(set);
}

void addActionFunctions(FunctionTable& table) {
  table["xrCreateActionSet"] = entry(&createActionSet);
  table["xrDestroyActionSet"] = entry(&destroyActionSet);
  table["xrCreateAction"] = entry(&createAction);
  table["xrDestroyAction"] = entry(&destroyAction);
  table["xrSuggestInteractionProfileBindings"] = entry(&suggestInteractionProfileBindings);
  table["xrAttachSessionActionSets"] = entry(&attachSessionActionSets);
  table["xrGetCurrentInteractionProfile"] = entry(&getCurrentInteractionProfile);
  table["xrGetActionStateBoolean"] = entry(&getActionStateBoolean);
  table["xrGetActionStateFloat"] = entry(&getActionStateFloat);
  table["xrGetActionStateVector2f"] = entry(&getActionStateVector2f);
  table["xrGetActionStatePose"] = entry(&getActionStatePose);
  table["xrSyncActions"] = entry(&syncActions);
  table["xrEnumerateBoundSourcesForAction"] = entry(&enumerateBoundSourcesForAction);
  table["xrGetInputSourceLocalizedName"] = entry(&getInputSourceLocalizedName);
  table["xrApplyHapticFeedback"] = entry(&applyHapticFeedback);
  table["xrStopHapticFeedback"] = entry(&stopHapticFeedback);
}

}  // namespace calvaria::xr_runtime
