#include "calvaria/scene/camera.hpp"

#include <algorithm>
#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace calvaria::render {
namespace {

struct ViewName {
  AnatomicalView view;
  std::string_view name;
};
constexpr std::array<ViewName, 6> kViewNames{{{AnatomicalView::Anterior, "anterior"},
                                              {AnatomicalView::Posterior, "posterior"},
                                              {AnatomicalView::Left, "left"},
                                              {AnatomicalView::Right, "right"},
                                              {AnatomicalView::Superior, "superior"},
                                              {AnatomicalView::Inferior, "inferior"}}};

}  // namespace

std::string_view anatomicalViewName(AnatomicalView view) {
  for (const ViewName& entry : kViewNames)
    if (entry.view == view) return entry.name;
  return "anterior";
}

std::optional<AnatomicalView> anatomicalViewNamed(std::string_view name) {
  for (const ViewName& entry : kViewNames)
    if (entry.name == name) return entry.view;
  return std::nullopt;
}

Bounds sceneBounds(const Scene& scene) {
  glm::vec3 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
  for (const SceneMesh& object : scene.meshes) {
    if (!object.visible || !object.mesh) continue;
    for (const glm::vec3& p : object.mesh->positions) {
      const glm::vec3 world = glm::vec3(object.transform * glm::vec4(p, 1.0f));
      low = glm::min(low, world);
      high = glm::max(high, world);
    }
  }
  // A point cloud drawn as balls has no mesh; markers on a mesh lie on it and leave its bounds be.
  if (low.x > high.x)
    for (const Marker& marker : scene.markers) {
      low = glm::min(low, marker.position - glm::vec3(marker.radius));
      high = glm::max(high, marker.position + glm::vec3(marker.radius));
    }
  if (low.x > high.x) return {};  // nothing visible
  return {low, high};
}

void OrbitCamera::setView(AnatomicalView view) {
  // LPS: +x is the patient's left, +y posterior, +z superior. `forward` is where the camera looks.
  glm::vec3 forward(0.0f, 1.0f, 0.0f), up(0.0f, 0.0f, 1.0f);
  switch (view) {
    case AnatomicalView::Anterior: forward = {0.0f, 1.0f, 0.0f}; break;
    case AnatomicalView::Posterior: forward = {0.0f, -1.0f, 0.0f}; break;
    case AnatomicalView::Left: forward = {-1.0f, 0.0f, 0.0f}; break;
    case AnatomicalView::Right: forward = {1.0f, 0.0f, 0.0f}; break;
    case AnatomicalView::Superior: forward = {0.0f, 0.0f, -1.0f}, up = {0.0f, -1.0f, 0.0f}; break;
    case AnatomicalView::Inferior: forward = {0.0f, 0.0f, 1.0f}, up = {0.0f, -1.0f, 0.0f}; break;
  }
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  orientation_ = glm::quat_cast(glm::mat3(right, up, -forward));
}

void OrbitCamera::fitTo(const Bounds& bounds, float aspect) {
  pivot_ = bounds.centre();
  sceneRadius_ = std::max(bounds.radius(), 1.0f);
  // Each corner of the box in the camera's axes (z toward the eye) must lie inside the view cone.
  const float tanHalfHeight = std::tan(0.5f * fieldOfView_) / 1.05f, tanHalfWidth = tanHalfHeight * aspect;
  const glm::quat toView = glm::inverse(orientation_);
  float distance = 1.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                      (corner & 4) ? bounds.max.z : bounds.min.z);
    const glm::vec3 v = toView * (p - pivot_);
    distance = std::max({distance, v.z + std::abs(v.x) / tanHalfWidth, v.z + std::abs(v.y) / tanHalfHeight});
  }
  distance_ = distance;
}

void OrbitCamera::orbit(float yawRadians, float pitchRadians) {
  const glm::vec3 up = orientation_ * glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 right = orientation_ * glm::vec3(1.0f, 0.0f, 0.0f);
  orientation_ = glm::normalize(glm::angleAxis(-yawRadians, up) * glm::angleAxis(-pitchRadians, right) * orientation_);
}

void OrbitCamera::orbitAbout(const glm::vec3& centre, float yawRadians, float pitchRadians) {
  const glm::vec3 up = orientation_ * glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 right = orientation_ * glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::quat turn = glm::angleAxis(-yawRadians, up) * glm::angleAxis(-pitchRadians, right);
  orientation_ = glm::normalize(turn * orientation_);
  pivot_ = centre + turn * (pivot_ - centre);
}

void OrbitCamera::zoomToward(const glm::vec3& point, float factor) {
  if (factor <= 0.0f) return;
  const float scale = std::max(distance_ / factor, 1.0f) / distance_;  // as zoom() clamps it
  distance_ *= scale;
  pivot_ = point + scale * (pivot_ - point);
}

void OrbitCamera::pan(const glm::vec2& millimetres) {
  pivot_ += orientation_ * glm::vec3(millimetres.x, millimetres.y, 0.0f);
}

void OrbitCamera::zoom(float factor) {
  if (factor > 0.0f) distance_ = std::max(distance_ / factor, 1.0f);
}

glm::vec3 OrbitCamera::eye() const { return pivot_ + orientation_ * glm::vec3(0.0f, 0.0f, distance_); }

CameraView OrbitCamera::cameraView(float aspect) const {
  CameraView camera;
  camera.view = glm::lookAtRH(eye(), pivot_, orientation_ * glm::vec3(0.0f, 1.0f, 0.0f));
  // The depth range holds the scene's bounding sphere wherever the eye is.
  const float nearPlane = std::max(distance_ - 2.0f * sceneRadius_, 0.01f * distance_);
  const float farPlane = distance_ + 2.0f * sceneRadius_;
  if (orthographic_) {
    // The height that perspective shows at the pivot, so that switching keeps the size.
    const float halfHeight = distance_ * std::tan(0.5f * fieldOfView_);
    camera.projection = glm::orthoRH_ZO(-halfHeight * aspect, halfHeight * aspect, -halfHeight, halfHeight, nearPlane, farPlane);
  } else {
    camera.projection = glm::perspectiveRH_ZO(fieldOfView_, aspect, nearPlane, farPlane);
  }
  return camera;
}

}  // namespace calvaria::render
