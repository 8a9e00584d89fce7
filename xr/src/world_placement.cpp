#include "calvaria/xr/world_placement.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace calvaria::xr {

glm::mat4 toGlm(const XrPosef& pose) {
  const glm::quat orientation(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  glm::mat4 matrix = glm::mat4_cast(orientation);
  matrix[3] = glm::vec4(pose.position.x, pose.position.y, pose.position.z, 1.0f);
  return matrix;
}

glm::mat4 placeInFrontOf(const glm::mat4& stageFromHead, const render::Bounds& bounds) {
  // LPS to the room with the face toward -z of a head looking along -z: patient's left to +x,
  // superior to +y, anterior to +z (a rotation: both are right-handed).
  const glm::mat4 roomFromPlan(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 0, 1));
  const glm::vec3 head(stageFromHead[3]);
  glm::vec3 ahead = -glm::vec3(stageFromHead[2]);
  ahead.y = 0.0f;
  if (glm::length(ahead) < 1e-3f) ahead = glm::vec3(0, 0, -1);  // looking straight down or up
  ahead = glm::normalize(ahead);
  const float heading = std::atan2(-ahead.x, -ahead.z);
  const glm::vec3 centre = head + kWorkingDistanceMetres * ahead - glm::vec3(0, kWorkingDropMetres, 0);
  return glm::translate(glm::mat4(1.0f), centre) * glm::rotate(glm::mat4(1.0f), heading, glm::vec3(0, 1, 0)) * roomFromPlan *
         glm::scale(glm::mat4(1.0f), glm::vec3(0.001f)) * glm::translate(glm::mat4(1.0f), -bounds.centre());
}

render::CameraView eyeView(const glm::mat4& stageFromEye, const XrFovf& fov, const glm::mat4& stageFromPlan) {
  render::CameraView camera;
  camera.view = glm::inverse(stageFromEye) * stageFromPlan;
  const float n = kNearClipMetres;
  camera.projection = glm::frustumRH_ZO(n * std::tan(fov.angleLeft), n * std::tan(fov.angleRight), n * std::tan(fov.angleDown),
                                        n * std::tan(fov.angleUp), n, kFarClipMetres);
  return camera;
}

}  // namespace calvaria::xr
