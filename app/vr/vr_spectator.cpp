#include "vr_spectator.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "calvaria/scene/camera.hpp"

namespace calvaria::app {
namespace {

// A 60 degree vertical field of view, as tan(30 degrees): written out, so that no build folds the
// tangent at compile time differently from the library at run time (the pictures are compared exactly).
constexpr float kTanHalfVerticalFieldOfView = 0.577350269f;
constexpr float kHeadMarkerRadiusMm = 60.0f;  // the surgeon's head, seen from the third person's place

}  // namespace

std::optional<SpectatorView> spectatorViewNamed(const std::string& name) {
  if (name == "eye") return SpectatorView::Eye;
  if (name == "third") return SpectatorView::ThirdPerson;
  return std::nullopt;
}

render::CameraView spectatorCamera(SpectatorView view, const xr::HeadsetFrame& frame, const glm::mat4& stageFromPlan,
                                   const glm::vec3& lookAt, float aspect) {
  glm::mat4 stageFromCamera = frame.stageFromEye[0];
  if (view == SpectatorView::ThirdPerson) {
    // 30 cm behind the head, 30 cm above it and 35 cm to its right, looking at the skull.
    const glm::vec3 head(frame.stageFromHead[3]);
    glm::vec3 ahead = -glm::vec3(frame.stageFromHead[2]);
    ahead.y = 0.0f;
    ahead = glm::length(ahead) > 1e-3f ? glm::normalize(ahead) : glm::vec3(0, 0, -1);
    const glm::vec3 right = glm::normalize(glm::cross(ahead, glm::vec3(0, 1, 0)));
    const glm::vec3 eye = head - 0.3f * ahead + 0.3f * glm::vec3(0, 1, 0) + 0.35f * right;
    stageFromCamera = glm::inverse(glm::lookAtRH(eye, glm::vec3(stageFromPlan * glm::vec4(lookAt, 1.0f)), glm::vec3(0, 1, 0)));
  }
  render::CameraView camera;
  camera.view = glm::inverse(stageFromCamera) * stageFromPlan;
  const float n = xr::kNearClipMetres, top = n * kTanHalfVerticalFieldOfView;
  camera.projection = glm::frustumRH_ZO(-top * aspect, top * aspect, -top, top, n, xr::kFarClipMetres);
  return camera;
}

Spectator::Spectator(SpectatorView view, const render::DesktopWindow& window, const render::GpuContext& gpu)
    : view_(view), window_(window), target_(gpu, window.createSurface(gpu.instance()), false) {}

void Spectator::draw(const render::Scene& scene, const xr::HeadsetFrame& frame, const glm::mat4& stageFromPlan) {
  render::pollWindowEvents();
  if (window_.shouldClose() || !frame.shouldRender) return;
  const VkExtent2D size = window_.framebufferSize();
  if (size.width == 0 || size.height == 0) return;
  render::Scene shown = scene;
  if (view_ == SpectatorView::ThirdPerson) {  // the surgeon's head, as a ball where it is
    const glm::mat4 planFromStage = glm::inverse(stageFromPlan);
    shown.markers.push_back({glm::vec3(planFromStage * frame.stageFromHead[3]), glm::vec3(0.55f, 0.6f, 0.7f),
                             kHeadMarkerRadiusMm * glm::length(glm::vec3(planFromStage[0])) / 1000.0f});
  }
  if (!lookAt_) lookAt_ = render::sceneBounds(scene).centre();
  const render::CameraView camera = spectatorCamera(view_, frame, stageFromPlan, *lookAt_, float(size.width) / float(size.height));
  if (target_.drawFrame(shown, camera, size)) ++drawn_;
}

}  // namespace calvaria::app
