// The simulated headset's script: settings (frames before the session ends, view size, capture
// frames, interaction profile) and keyframed tracks of head and hand poses and controller inputs,
// interpolated between keyframes. Times are in frames of the simulated 90 Hz display.
//
//   # comment
//   frames 300                           end the session after 300 submitted frames
//   view_size 640 480                    recommended size of each eye's image
//   profile /interaction_profiles/oculus/touch_controller
//   capture 10 299                       frames whose submitted eye images are written to PNG
//   offer stage no                       a headset without STAGE space (or: offer depth no, no
//                                        XR_KHR_composition_layer_depth; offer hands no, no
//                                        XR_EXT_hand_tracking; offer controllers no, bare hands)
//   /user/hand/right/hand 0.1 1.3 -0.3  0 0 0   a tracked hand's palm (pose as below), fingers ahead
//   /user/hand/right/pinch 1             thumb and index tips together (0 apart .. 1 touching)
//   /user/hand/right/grasp 1             the hand closed (0 open .. 1 a fist)
//   lose_session 20                      the session is lost after frame 20 (a headset unplugged)
//   at 0                                 the keyframes below are at frame 0
//   /user/head 0 1.6 0  0 0 0            a pose: x y z in metres, yaw pitch roll in degrees
//   /user/hand/right/input/aim/pose 0.2 1.4 -0.3  0 -20 0
//   /user/hand/right/input/trigger/value 0
//   at 30
//   /user/hand/right/input/trigger/value 1
//   /user/hand/right/input/thumbstick 0.5 0    two numbers: a 2D input
//
// Poses interpolate linearly (orientation by slerp), .../click and .../touch inputs step, other
// inputs interpolate linearly. Before its first keyframe a track holds its first value.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace calvaria::xr_runtime {

struct SimulatedPose {
  glm::vec3 position{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
};

class InputScript {
 public:
  // Throws std::runtime_error naming the file and line of a malformed line.
  static InputScript load(const std::string& path);
  static InputScript parse(const std::string& text, const std::string& name);

  std::optional<long> frameLimit;
  std::optional<std::pair<int, int>> viewSize;
  std::string profile;
  std::set<long> captureFrames;
  bool offerStage = true, offerDepth = true, offerHands = true, offerControllers = true;
  std::optional<long> loseSessionAfter;

  // The track's value at a (fractional) frame, or nothing without such a track.
  std::optional<SimulatedPose> pose(const std::string& path, double frame) const;
  std::optional<std::vector<float>> values(const std::string& path, double frame) const;

  static bool isPosePath(const std::string& path);
  bool hasTrack(const std::string& path) const { return tracks_.count(path) > 0; }

 private:
  struct Key {
    double frame;
    std::vector<float> values;  // a pose: x y z, then the quaternion x y z w
  };
  const std::vector<Key>* track(const std::string& path) const;
  std::map<std::string, std::vector<Key>> tracks_;
};

}  // namespace calvaria::xr_runtime
