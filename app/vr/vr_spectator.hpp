#pragma once
// The desktop window beside the headset, so that a class or a colleague sees what the surgeon does:
// through the surgeon's left eye (with the window's own aspect, not the lens's), or from a third
// person's place, behind and above the surgeon's right shoulder, looking at the skull, with the
// surgeon's head and hands drawn.

#include <optional>
#include <string>

#include <glm/mat4x4.hpp>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/desktop_window.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/window_target.hpp"
#include "calvaria/xr/headset.hpp"
#include "calvaria/xr/world_placement.hpp"

namespace calvaria::app {

enum class SpectatorView { Eye, ThirdPerson };
std::optional<SpectatorView> spectatorViewNamed(const std::string& name);  // "eye", "third"

// The spectator's camera onto the plan for a window of `aspect` (width / height); the third person
// looks at `lookAt` (plan mm: the skull's middle).
render::CameraView spectatorCamera(SpectatorView view, const xr::HeadsetFrame& frame, const glm::mat4& stageFromPlan,
                                   const glm::vec3& lookAt, float aspect);

class Spectator {
 public:
  Spectator(SpectatorView view, const render::DesktopWindow& window, const render::GpuContext& gpu);
  // Draws the frame the headset just showed; nothing once the window is closed or while minimised.
  void draw(const render::Scene& scene, const xr::HeadsetFrame& frame, const glm::mat4& stageFromPlan);
  const render::WindowTarget& target() const { return target_; }
  std::size_t framesDrawn() const { return drawn_; }

 private:
  SpectatorView view_;
  const render::DesktopWindow& window_;
  render::WindowTarget target_;
  std::size_t drawn_ = 0;
  std::optional<glm::vec3> lookAt_;  // the skull's middle when the spectator first looked
};

}  // namespace calvaria::app
