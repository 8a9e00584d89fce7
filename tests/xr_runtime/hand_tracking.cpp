// XR_EXT_hand_tracking: the 26 joints of each simulated hand, made from the script's palm pose and
// how far the hand pinches (thumb and index tips together) and grasps (fingers curled into a fist).
#include <algorithm>
#include <array>

#include "runtime.hpp"

namespace calvaria::xr_runtime {
namespace {

constexpr float kJointRadius = 0.008f;  // metres

// An open right hand in its palm's frame (metres; fingers toward -z, the back of the hand +y, the
// thumb toward -x); a left hand is its mirror image in x.
struct OpenHand {
  std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT> joints;
};
OpenHand openRightHand() {
  OpenHand hand;
  hand.joints[XR_HAND_JOINT_PALM_EXT] = {0.0f, 0.0f, 0.0f};
  hand.joints[XR_HAND_JOINT_WRIST_EXT] = {0.0f, 0.0f, 0.05f};
  hand.joints[XR_HAND_JOINT_THUMB_METACARPAL_EXT] = {-0.02f, 0.0f, 0.02f};
  hand.joints[XR_HAND_JOINT_THUMB_PROXIMAL_EXT] = {-0.04f, 0.0f, -0.01f};
  hand.joints[XR_HAND_JOINT_THUMB_DISTAL_EXT] = {-0.05f, 0.0f, -0.04f};
  hand.joints[XR_HAND_JOINT_THUMB_TIP_EXT] = {-0.055f, 0.0f, -0.065f};
  const float across[4] = {-0.02f, -0.005f, 0.01f, 0.025f};  // index, middle, ring, little
  const float along[5] = {0.03f, -0.03f, -0.07f, -0.095f, -0.115f};  // metacarpal .. tip
  for (int finger = 0; finger < 4; ++finger)
    for (int joint = 0; joint < 5; ++joint)
      hand.joints[XR_HAND_JOINT_INDEX_METACARPAL_EXT + 5 * finger + joint] = {across[finger], 0.0f, along[joint]};
  return hand;
}

// The joints with the pinch and grasp applied, in the palm's frame of a right hand.
std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT> posedRightHand(float pinch, float grasp) {
  std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT> joints = openRightHand().joints;
  // A fist: each finger's last three joints curl under the palm.
  for (int finger = 0; finger < 4; ++finger)
    for (int joint = 2; joint < 5; ++joint) {
      glm::vec3& p = joints[XR_HAND_JOINT_INDEX_METACARPAL_EXT + 5 * finger + joint];
      const glm::vec3 curled(p.x, -0.02f - 0.005f * float(joint - 2), -0.03f + 0.01f * float(joint - 2));
      p += grasp * (curled - p);
    }
  // A pinch: the thumb's and the index finger's tips meet between them.
  const glm::vec3 meeting(-0.035f, -0.01f, -0.075f);
  for (XrHandJointEXT joint : {XR_HAND_JOINT_THUMB_TIP_EXT, XR_HAND_JOINT_INDEX_TIP_EXT}) joints[joint] += pinch * (meeting - joints[joint]);
  joints[XR_HAND_JOINT_THUMB_DISTAL_EXT] += 0.5f * pinch * (meeting - joints[XR_HAND_JOINT_THUMB_DISTAL_EXT]);
  joints[XR_HAND_JOINT_INDEX_DISTAL_EXT] += 0.5f * pinch * (meeting - joints[XR_HAND_JOINT_INDEX_DISTAL_EXT]);
  return joints;
}

XRAPI_ATTR XrResult XRAPI_CALL createHandTracker(XrSession handle, const XrHandTrackerCreateInfoEXT* info, XrHandTrackerEXT* tracker) {
  std::lock_guard lock(runtimeLock());
  Session* session = live<Session>(reinterpret_cast<std::uint64_t>(handle));
  if (!session) return XR_ERROR_HANDLE_INVALID;
  if (!info || !tracker || info->type != XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT) return XR_ERROR_VALIDATION_FAILURE;
  if (info->hand != XR_HAND_LEFT_EXT && info->hand != XR_HAND_RIGHT_EXT) return XR_ERROR_VALIDATION_FAILURE;
  if (info->handJointSet != XR_HAND_JOINT_SET_DEFAULT_EXT) return XR_ERROR_VALIDATION_FAILURE;
  auto* made = new HandTracker{session, info->hand};
  session->handTrackers.push_back(made);
  *tracker = reinterpret_cast<XrHandTrackerEXT>(track(made));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL destroyHandTracker(XrHandTrackerEXT handle) {
  std::lock_guard lock(runtimeLock());
  HandTracker* tracker = live<HandTracker>(reinterpret_cast<std::uint64_t>(handle));
  if (!tracker) return XR_ERROR_HANDLE_INVALID;
  std::erase(tracker->session->handTrackers, tracker);
  forget(tracker);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL locateHandJoints(XrHandTrackerEXT handle, const XrHandJointsLocateInfoEXT* info, XrHandJointLocationsEXT* locations) {
  std::lock_guard lock(runtimeLock());
  HandTracker* tracker = live<HandTracker>(reinterpret_cast<std::uint64_t>(handle));
  if (!tracker) return XR_ERROR_HANDLE_INVALID;
  if (!info || !locations || info->type != XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT || locations->type != XR_TYPE_HAND_JOINT_LOCATIONS_EXT ||
      locations->jointCount != XR_HAND_JOINT_COUNT_EXT || !locations->jointLocations)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->time <= 0) return XR_ERROR_TIME_INVALID;
  Session& session = *tracker->session;
  Space* base = live<Space>(reinterpret_cast<std::uint64_t>(info->baseSpace));
  if (!base || base->session != &session) return XR_ERROR_HANDLE_INVALID;
  if (session.lost) return XR_ERROR_SESSION_LOST;
  Report& report = session.instance->report;
  ++(info->time == displayTimeOf(session.waitedFrame) ? report.posesAtPredictedTime : report.posesAtOtherTimes);
  for (auto* next = static_cast<XrBaseOutStructure*>(locations->next); next; next = next->next)
    if (next->type == XR_TYPE_HAND_JOINT_VELOCITIES_EXT) {
      auto* velocities = reinterpret_cast<XrHandJointVelocitiesEXT*>(next);
      for (std::uint32_t k = 0; k < velocities->jointCount; ++k) velocities->jointVelocities[k].velocityFlags = 0;
    }
  const std::string side = tracker->hand == XR_HAND_LEFT_EXT ? "/user/hand/left/" : "/user/hand/right/";
  const double frame = frameAt(info->time);
  const InputScript& script = session.instance->settings.script;
  const std::optional<SimulatedPose> palm = script.pose(side + "hand", frame);
  const std::optional<SimulatedPose> basePose = spacePose(*base, frame);
  locations->isActive = palm && basePose ? XR_TRUE : XR_FALSE;
  if (!locations->isActive) {
    for (std::uint32_t k = 0; k < XR_HAND_JOINT_COUNT_EXT; ++k) locations->jointLocations[k] = {0, {{0, 0, 0, 1}, {0, 0, 0}}, 0.0f};
    return XR_SUCCESS;
  }
  const auto scalar = [&](const char* name) {
    const std::optional<std::vector<float>> value = script.values(side + name, frame);
    return value ? std::clamp((*value)[0], 0.0f, 1.0f) : 0.0f;
  };
  const std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT> joints = posedRightHand(scalar("pinch"), scalar("grasp"));
  const SimulatedPose baseFromPalm = compose(inverse(*basePose), *palm);
  const float mirror = tracker->hand == XR_HAND_LEFT_EXT ? -1.0f : 1.0f;
  for (std::uint32_t k = 0; k < XR_HAND_JOINT_COUNT_EXT; ++k) {
    const glm::vec3 local(mirror * joints[k].x, joints[k].y, joints[k].z);
    XrHandJointLocationEXT& location = locations->jointLocations[k];
    location.pose = toXr(compose(baseFromPalm, {local, {1, 0, 0, 0}}));
    location.radius = kJointRadius;
    location.locationFlags = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
                             XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
  }
  return XR_SUCCESS;
}

}  // namespace

void addHandTrackingFunctions(FunctionTable& table) {
  table["xrCreateHandTrackerEXT"] = entry(&createHandTracker);
  table["xrDestroyHandTrackerEXT"] = entry(&destroyHandTracker);
  table["xrLocateHandJointsEXT"] = entry(&locateHandJoints);
}

}  // namespace calvaria::xr_runtime
