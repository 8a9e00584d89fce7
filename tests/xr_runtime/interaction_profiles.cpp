#include "interaction_profiles.hpp"

namespace calvaria::xr_runtime {
namespace {

InteractionProfile makeProfile(const std::string& path, const std::string& name, const std::vector<std::string>& both,
                               const std::vector<std::string>& leftOnly = {}, const std::vector<std::string>& rightOnly = {}) {
  InteractionProfile profile{path, name, {}};
  for (const char* hand : {"left", "right"}) {
    const std::string prefix = std::string("/user/hand/") + hand + "/";
    for (const std::string& component : both) profile.components.push_back(prefix + component);
    for (const std::string& component : hand == std::string("left") ? leftOnly : rightOnly) profile.components.push_back(prefix + component);
  }
  return profile;
}

}  // namespace

const std::vector<InteractionProfile>& knownInteractionProfiles() {
  static const std::vector<InteractionProfile> profiles = {
      makeProfile("/interaction_profiles/khr/simple_controller", "Simple Controller",
                  {"input/select/click", "input/menu/click", "input/grip/pose", "input/aim/pose", "output/haptic"}),
      makeProfile("/interaction_profiles/oculus/touch_controller", "Oculus Touch Controller",
                  {"input/squeeze/value", "input/trigger/value", "input/trigger/touch", "input/thumbstick", "input/thumbstick/x",
                   "input/thumbstick/y", "input/thumbstick/click", "input/thumbstick/touch", "input/thumbrest/touch",
                   "input/grip/pose", "input/aim/pose", "output/haptic"},
                  {"input/x/click", "input/x/touch", "input/y/click", "input/y/touch", "input/menu/click"},
                  {"input/a/click", "input/a/touch", "input/b/click", "input/b/touch", "input/system/click"}),
      makeProfile("/interaction_profiles/valve/index_controller", "Valve Index Controller",
                  {"input/system/click", "input/system/touch", "input/a/click", "input/a/touch", "input/b/click", "input/b/touch",
                   "input/squeeze/value", "input/squeeze/force", "input/trigger/click", "input/trigger/value", "input/trigger/touch",
                   "input/thumbstick", "input/thumbstick/x", "input/thumbstick/y", "input/thumbstick/click",
                   "input/thumbstick/touch", "input/trackpad", "input/trackpad/x", "input/trackpad/y", "input/trackpad/force",
                   "input/trackpad/touch", "input/grip/pose", "input/aim/pose", "output/haptic"}),
      makeProfile("/interaction_profiles/htc/vive_controller", "HTC Vive Controller",
                  {"input/system/click", "input/squeeze/click", "input/menu/click", "input/trigger/click", "input/trigger/value",
                   "input/trackpad", "input/trackpad/x", "input/trackpad/y", "input/trackpad/click", "input/trackpad/touch",
                   "input/grip/pose", "input/aim/pose", "output/haptic"}),
      makeProfile("/interaction_profiles/microsoft/motion_controller", "Microsoft Mixed Reality Motion Controller",
                  {"input/menu/click", "input/squeeze/click", "input/trigger/value", "input/thumbstick", "input/thumbstick/x",
                   "input/thumbstick/y", "input/thumbstick/click", "input/trackpad", "input/trackpad/x", "input/trackpad/y",
                   "input/trackpad/click", "input/trackpad/touch", "input/grip/pose", "input/aim/pose", "output/haptic"}),
  };
  return profiles;
}

const InteractionProfile* findInteractionProfile(const std::string& path) {
  for (const InteractionProfile& profile : knownInteractionProfiles())
    if (profile.path == path) return &profile;
  return nullptr;
}

bool profileHasBinding(const InteractionProfile& profile, const std::string& binding) {
  for (const std::string& component : profile.components) {
    if (component == binding) return true;
    if (component.size() > binding.size() && component.compare(0, binding.size(), binding) == 0 && component[binding.size()] == '/')
      return true;
  }
  return false;
}

}  // namespace calvaria::xr_runtime
