// Reference spaces (view, local, stage), action spaces on pose actions, and locating one in another,
// all from the scripted poses of the head and the hands.
#include <algorithm>
#include <cmath>

#include "runtime.hpp"

namespace calvaria::xr_runtime {
namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

constexpr XrReferenceSpaceType kReferenceSpaces[] = {XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL,
                                                     XR_REFERENCE_SPACE_TYPE_STAGE};
constexpr float kStageHalfWidth = 1.5f, kStageHalfDepth = 1.5f;  // a 3 m x 3 m play area

bool validPose(const XrPosef& pose) {
  const XrQuaternionf& q = pose.orientation;
  const float norm = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  return std::abs(norm - 1.0f) < 1e-3f && std::isfinite(pose.position.x) && std::isfinite(pose.position.y) && std::isfinite(pose.position.z);
}

#define CALVARIA_SESSION(handle)                                                         \
  std::lock_guard lock(runtimeLock());                                                   \
  Session* session = live<Session>(reinterpret_cast<std::uint64_t>(handle));            \
  if (!session) return XR_ERROR_HANDLE_INVALID

// The spaces this headset has: all three, or without STAGE when the script says so.
bool offered(const Session& session, XrReferenceSpaceType type) {
  if (type == XR_REFERENCE_SPACE_TYPE_STAGE && !session.instance->settings.script.offerStage) return false;
  return std::find(std::begin(kReferenceSpaces), std::end(kReferenceSpaces), type) != std::end(kReferenceSpaces);
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateReferenceSpaces(XrSession handle, uint32_t capacity, uint32_t* count, XrReferenceSpaceType* spaces) {
  CALVARIA_SESSION(handle);
  std::vector<XrReferenceSpaceType> types;
  for (XrReferenceSpaceType type : kReferenceSpaces)
    if (offered(*session, type)) types.push_back(type);
  return enumerate(capacity, count, spaces, types);
}

XRAPI_ATTR XrResult XRAPI_CALL createReferenceSpace(XrSession handle, const XrReferenceSpaceCreateInfo* info, XrSpace* space) {
  CALVARIA_SESSION(handle);
  if (!info || !space || info->type != XR_TYPE_REFERENCE_SPACE_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!offered(*session, info->referenceSpaceType)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
  if (!validPose(info->poseInReferenceSpace)) return XR_ERROR_POSE_INVALID;
  auto* made = new Space{session, info->referenceSpaceType, nullptr, XR_NULL_PATH, info->poseInReferenceSpace};
  session->spaces.push_back(made);
  *space = reinterpret_cast<XrSpace>(track(made));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL getReferenceSpaceBoundsRect(XrSession handle, XrReferenceSpaceType type, XrExtent2Df* bounds) {
  CALVARIA_SESSION(handle);
  if (!bounds) return XR_ERROR_VALIDATION_FAILURE;
  if (!offered(*session, type)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
  if (type != XR_REFERENCE_SPACE_TYPE_STAGE) {
    *bounds = {0.0f, 0.0f};
    return XR_SPACE_BOUNDS_UNAVAILABLE;
  }
  *bounds = {2 * kStageHalfWidth, 2 * kStageHalfDepth};
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL createActionSpace(XrSession handle, const XrActionSpaceCreateInfo* info, XrSpace* space) {
  CALVARIA_SESSION(handle);
  if (!info || !space || info->type != XR_TYPE_ACTION_SPACE_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  Action* action = live<Action>(reinterpret_cast<std::uint64_t>(info->action));
  if (!action || action->set->instance != session->instance) return XR_ERROR_HANDLE_INVALID;
  if (action->type != XR_ACTION_TYPE_POSE_INPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (info->subactionPath != XR_NULL_PATH &&
      std::find(action->subactionPaths.begin(), action->subactionPaths.end(), info->subactionPath) == action->subactionPaths.end())
    return XR_ERROR_PATH_UNSUPPORTED;
  if (!validPose(info->poseInActionSpace)) return XR_ERROR_POSE_INVALID;
  auto* made = new Space{session, std::nullopt, action, info->subactionPath, info->poseInActionSpace};
  session->spaces.push_back(made);
  *space = reinterpret_cast<XrSpace>(track(made));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL destroySpace(XrSpace handle) {
  std::lock_guard lock(runtimeLock());
  Space* space = live<Space>(reinterpret_cast<std::uint64_t>(handle));
  if (!space) return XR_ERROR_HANDLE_INVALID;
  std::erase(space->session->spaces, space);
  forget(space);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL locateSpace(XrSpace spaceHandle, XrSpace baseHandle, XrTime time, XrSpaceLocation* location) {
  std::lock_guard lock(runtimeLock());
  Space* space = live<Space>(reinterpret_cast<std::uint64_t>(spaceHandle));
  Space* base = live<Space>(reinterpret_cast<std::uint64_t>(baseHandle));
  if (!space || !base || space->session != base->session) return XR_ERROR_HANDLE_INVALID;
  if (!location || location->type != XR_TYPE_SPACE_LOCATION) return XR_ERROR_VALIDATION_FAILURE;
  if (time <= 0) return XR_ERROR_TIME_INVALID;
  Session& session = *space->session;
  Report& report = session.instance->report;
  ++(time == displayTimeOf(session.waitedFrame) ? report.posesAtPredictedTime : report.posesAtOtherTimes);
  for (auto* next = static_cast<XrBaseOutStructure*>(location->next); next; next = next->next)
    if (next->type == XR_TYPE_SPACE_VELOCITY) reinterpret_cast<XrSpaceVelocity*>(next)->velocityFlags = 0;
  const double frame = frameAt(time);
  const std::optional<SimulatedPose> pose = spacePose(*space, frame), basePose = spacePose(*base, frame);
  if (!pose || !basePose) {
    location->locationFlags = 0;
    location->pose = {{0, 0, 0, 1}, {0, 0, 0}};
    return XR_SUCCESS;
  }
  location->pose = toXr(compose(inverse(*basePose), *pose));
  location->locationFlags = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
                            XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
  return XR_SUCCESS;
}

// Where the simulated hands are when the script does not say: in front of the chest, pointing ahead.
SimulatedPose restingHand(const std::string& path) {
  const bool left = path.rfind("/user/hand/left/", 0) == 0;
  return {{left ? -0.2f : 0.2f, 1.3f, -0.35f}, {1, 0, 0, 0}};
}

}  // namespace

SimulatedPose fromXr(const XrPosef& pose) {
  return {{pose.position.x, pose.position.y, pose.position.z},
          glm::normalize(glm::quat(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z))};
}

XrPosef toXr(const SimulatedPose& pose) {
  return {{pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w},
          {pose.position.x, pose.position.y, pose.position.z}};
}

SimulatedPose compose(const SimulatedPose& a, const SimulatedPose& b) {
  return {a.position + a.orientation * b.position, glm::normalize(a.orientation * b.orientation)};
}

SimulatedPose inverse(const SimulatedPose& pose) {
  const glm::quat turned = glm::conjugate(pose.orientation);
  return {-(turned * pose.position), turned};
}

SimulatedPose headPose(const Instance& instance, double frame) {
  return instance.settings.script.pose("/user/head", frame).value_or(SimulatedPose{{0.0f, 1.6f, 0.0f}, {1, 0, 0, 0}});
}

std::optional<SimulatedPose> inputPose(const Instance& instance, const std::string& path, double frame) {
  const InputScript& script = instance.settings.script;
  std::string posePath = endsWith(path, "/pose") ? path : path + "/pose";
  if (auto pose = script.pose(posePath, frame)) return pose;
  // A hand scripted by one of its poses moves both.
  for (const auto& [one, other] : {std::pair{"/input/aim/pose", "/input/grip/pose"}, std::pair{"/input/grip/pose", "/input/aim/pose"}})
    if (endsWith(posePath, one))
      if (auto pose = script.pose(posePath.substr(0, posePath.size() - std::string(one).size()) + other, frame)) return pose;
  if (posePath.rfind("/user/hand/", 0) == 0 && (endsWith(posePath, "/aim/pose") || endsWith(posePath, "/grip/pose")))
    return restingHand(posePath);
  return std::nullopt;
}

std::vector<float> inputValues(const Instance& instance, const std::string& path, double frame) {
  const InputScript& script = instance.settings.script;
  if (auto values = script.values(path, frame)) return *values;
  // A component of a 2D input (thumbstick/x) is one of its two numbers.
  for (const auto& [suffix, index] : {std::pair{"/x", 0}, std::pair{"/y", 1}}) {
    if (!endsWith(path, suffix)) continue;
    if (auto parent = script.values(path.substr(0, path.size() - 2), frame); parent && parent->size() == 2) return {(*parent)[index]};
  }
  // A click read from a scripted value, a value from a scripted click, an identifier from either.
  const auto swapEnd = [&](const std::string& from, const std::string& to) -> std::optional<std::vector<float>> {
    if (!endsWith(path, from)) return std::nullopt;
    return script.values(path.substr(0, path.size() - from.size()) + to, frame);
  };
  if (auto values = swapEnd("/click", "/value")) return {(*values)[0] >= 0.5f ? 1.0f : 0.0f};
  if (auto values = swapEnd("/value", "/click")) return *values;
  for (const char* component : {"/value", "/click"})
    if (auto values = script.values(path + component, frame)) return *values;
  return {};
}

std::optional<SimulatedPose> spacePose(const Space& space, double frame) {
  const Session& session = *space.session;
  SimulatedPose origin;
  if (space.reference) {
    if (*space.reference == XR_REFERENCE_SPACE_TYPE_VIEW) origin = headPose(*session.instance, frame);
    if (*space.reference == XR_REFERENCE_SPACE_TYPE_LOCAL) origin = session.localOrigin;
  } else {
    std::optional<SimulatedPose> found;
    for (const std::string& path : boundPaths(session, *space.action, space.subactionPath))
      if ((found = inputPose(*session.instance, path, frame))) break;
    if (!found) return std::nullopt;
    origin = *found;
  }
  return compose(origin, fromXr(space.offset));
}

void addSpaceFunctions(FunctionTable& table) {
  table["xrEnumerateReferenceSpaces"] = entry(&enumerateReferenceSpaces);
  table["xrCreateReferenceSpace"] = entry(&createReferenceSpace);
  table["xrGetReferenceSpaceBoundsRect"] = entry(&getReferenceSpaceBoundsRect);
  table["xrCreateActionSpace"] = entry(&createActionSpace);
  table["xrLocateSpace"] = entry(&locateSpace);
  table["xrDestroySpace"] = entry(&destroySpace);
}

}  // namespace calvaria::xr_runtime
