#pragma once
// `calvaria vr`: a plan in the headset, and the frame loop that runs it. Each frame the runtime is
// asked when the frame will be seen; the hands (controllers, or bare hands standing in for them) are
// read for that time and act on the plan through the same editing controls as the desktop's mouse;
// the scene with the hands, rays and menu is drawn to both eyes, and then to the spectator window.

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/renderer/desktop_window.hpp"
#include "calvaria/xr/controller_actions.hpp"
#include "calvaria/xr/hand_tracking.hpp"
#include "calvaria/xr/headset.hpp"
#include "ct_slices.hpp"
#include "editing_controls.hpp"
#include "vr_controls.hpp"
#include "vr_spectator.hpp"

struct ImGuiContext;

namespace calvaria::app {

// What `calvaria vr` was asked for on the command line.
struct VrOptions {
  std::string planFile;  // empty: the bundled osteotomy plan, to look at
  std::string bindingsFile, spectatorName, spectatorSize = "960x540", screenshot;
  std::string ct, window;           // the CT of the slices (default: the plan's volume input), their window
  std::vector<std::string> slices;  // shown from the start: axial, coronal, sagittal or AXIS:MM
  int frames = 0;
  bool validation = false;
};

class VrSession {
 public:
  // Opens the plan, the spectator's window (before the headset: the Vulkan the runtime makes must
  // be able to show it) and the headset. Throws Error for bad input, no display for the spectator,
  // or no runtime or headset.
  explicit VrSession(VrOptions options);
  ~VrSession();
  VrSession(const VrSession&) = delete;
  VrSession& operator=(const VrSession&) = delete;

  // Frames until the runtime ends the session (the user, Ctrl+C, or --frames asked it to), then the
  // spectator's --screenshot, the validation check and the timings.
  void run();

 private:
  void frame();  // one frame the runtime asked for
  const render::Scene& currentScene() { return session_ ? session_->scene() : looked_; }

  VrOptions options_;
  std::optional<interaction::EditingSession> session_;
  render::Scene looked_;
  std::optional<CtSlices> ct_;  // the plan's CT, its slices planes in the room
  std::optional<render::DesktopWindow> window_;  // the spectator's
  std::optional<xr::Headset> headset_;
  std::optional<xr::ControllerActions> hands_;
  std::optional<xr::HandTracking> bareHands_;
  ImGuiContext* ui_ = nullptr;  // the menu's, its display the panel on the left hand
  std::optional<EditingControls> controls_;
  std::optional<VrControls> vr_;
  std::optional<Spectator> spectator_;
  std::optional<glm::mat4> stageFromPlan_;  // placed in front of the head at the first frame shown
  std::vector<double> frameMilliseconds_, cpuMilliseconds_, inputMilliseconds_, recordMilliseconds_;
  int shown_ = 0;
  bool exitRequested_ = false;
};

}  // namespace calvaria::app
