// The interaction profiles the simulated headset knows (OpenXR 1.0 section 6.4), with the input and
// output paths each one has, so that suggested bindings are checked as a real runtime checks them.
#pragma once

#include <string>
#include <vector>

namespace calvaria::xr_runtime {

struct InteractionProfile {
  std::string path;       // /interaction_profiles/oculus/touch_controller
  std::string name;       // Oculus Touch Controller
  std::vector<std::string> components;  // full paths: /user/hand/left/input/x/click, ...
};

const std::vector<InteractionProfile>& knownInteractionProfiles();
const InteractionProfile* findInteractionProfile(const std::string& path);

// Whether a binding path names one of the profile's components, or an identifier of one
// (".../input/trigger" for ".../input/trigger/value").
bool profileHasBinding(const InteractionProfile& profile, const std::string& binding);

}  // namespace calvaria::xr_runtime
