#include "calvaria/xr/hand_tracking.hpp"

#include "calvaria/xr/world_placement.hpp"
#include "calvaria/xr/xr_error.hpp"

namespace calvaria::xr {

HandTracking::HandTracking(XrInstance instance, XrSession session) {
  CALVARIA_XR(xrGetInstanceProcAddr(instance, "xrCreateHandTrackerEXT", reinterpret_cast<PFN_xrVoidFunction*>(&create_)));
  CALVARIA_XR(xrGetInstanceProcAddr(instance, "xrDestroyHandTrackerEXT", reinterpret_cast<PFN_xrVoidFunction*>(&destroy_)));
  CALVARIA_XR(xrGetInstanceProcAddr(instance, "xrLocateHandJointsEXT", reinterpret_cast<PFN_xrVoidFunction*>(&locateJoints_)));
  for (int hand = 0; hand < 2; ++hand) {
    XrHandTrackerCreateInfoEXT info{XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT};
    info.hand = hand == 0 ? XR_HAND_LEFT_EXT : XR_HAND_RIGHT_EXT;
    info.handJointSet = XR_HAND_JOINT_SET_DEFAULT_EXT;
    CALVARIA_XR(create_(session, &info, &trackers_[hand]));
  }
}

HandTracking::~HandTracking() {
  for (XrHandTrackerEXT tracker : trackers_)
    if (tracker) destroy_(tracker);
}

void HandTracking::locate(XrSpace room, XrTime displayTime) {
  for (int hand = 0; hand < 2; ++hand) {
    std::array<XrHandJointLocationEXT, XR_HAND_JOINT_COUNT_EXT> located{};
    XrHandJointsLocateInfoEXT info{XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT};
    info.baseSpace = room;
    info.time = displayTime;
    XrHandJointLocationsEXT locations{XR_TYPE_HAND_JOINT_LOCATIONS_EXT};
    locations.jointCount = XR_HAND_JOINT_COUNT_EXT;
    locations.jointLocations = located.data();
    CALVARIA_XR(locateJoints_(trackers_[hand], &info, &locations));
    const XrSpaceLocationFlags needed = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
    joints_[hand].reset();
    if (!locations.isActive || (located[XR_HAND_JOINT_PALM_EXT].locationFlags & needed) != needed) continue;
    std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT> positions;
    for (std::size_t k = 0; k < positions.size(); ++k) {
      const XrVector3f& p = located[k].pose.position;
      positions[k] = {p.x, p.y, p.z};
    }
    joints_[hand] = positions;
    stageFromPalm_[hand] = toGlm(located[XR_HAND_JOINT_PALM_EXT].pose);
  }
}

void HandTracking::standIn(std::array<HandState, 2>& hands) {
  for (int hand = 0; hand < 2; ++hand) {
    if (hands[hand].aimTracked || !joints_[hand]) continue;  // the controller, where it is held
    const std::array<glm::vec3, XR_HAND_JOINT_COUNT_EXT>& joint = *joints_[hand];
    HandState state;
    state.aimTracked = state.gripTracked = true;
    state.stageFromAim = state.stageFromGrip = stageFromPalm_[hand];
    const float pinch = glm::length(joint[XR_HAND_JOINT_THUMB_TIP_EXT] - joint[XR_HAND_JOINT_INDEX_TIP_EXT]);
    pinching_[hand] = pinching_[hand] ? pinch < kPinchReleaseMetres : pinch < kPinchMetres;
    float curl = 0.0f;
    for (XrHandJointEXT tip : {XR_HAND_JOINT_MIDDLE_TIP_EXT, XR_HAND_JOINT_RING_TIP_EXT, XR_HAND_JOINT_LITTLE_TIP_EXT})
      curl += glm::length(joint[tip] - joint[XR_HAND_JOINT_PALM_EXT]) / 3.0f;
    state.grab = curl < kFistMetres;
    // A fist is no pinch, however near the thumb comes.
    const bool pinched = pinching_[hand] && !state.grab;
    if (hand == 0) state.menu = pinched;
    else state.select = pinched;
    hands[hand] = state;
  }
}

}  // namespace calvaria::xr
