// Where the skull is put in the room and how each eye sees it: life size, its middle 45 cm ahead of
// and 25 cm below the eyes whatever way the head turned, the face toward the user, and the eye's
// camera taking that middle to the middle of a symmetric view. Tolerances in mm.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "calvaria/xr/world_placement.hpp"

namespace calvaria::xr {
namespace {

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

const render::Bounds kSkull{{-66.0f, -107.0f, 0.0f}, {64.0f, 84.0f, 208.0f}};  // the bundled skull, mm

TEST(WorldPlacement, TheSkullIsLifeSizeInFrontOfTheHeadWithItsFaceTowardTheUser) {
  for (const float headingDegrees : {0.0f, 90.0f, -135.0f}) {
    // A head at 1.6 m, turned about the vertical and looking 20 degrees down (the tilt does not count).
    const glm::mat4 head = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 1.6f, -0.2f)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(headingDegrees), glm::vec3(0, 1, 0)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(-20.0f), glm::vec3(1, 0, 0));
    const glm::mat4 stageFromPlan = placeInFrontOf(head, kSkull);
    const float heading = glm::radians(headingDegrees);
    const glm::vec3 ahead(-std::sin(heading), 0.0f, -std::cos(heading));
    const glm::vec3 expected = glm::vec3(0.3f, 1.6f, -0.2f) + kWorkingDistanceMetres * ahead - glm::vec3(0, kWorkingDropMetres, 0);
    EXPECT_NEAR(glm::length(apply(stageFromPlan, kSkull.centre()) - expected) * 1000.0f, 0.0f, 0.01f) << headingDegrees;
    // Life size: 100 mm in the plan is 0.1 m in the room.
    EXPECT_NEAR(glm::length(apply(stageFromPlan, kSkull.centre() + glm::vec3(100, 0, 0)) - apply(stageFromPlan, kSkull.centre())), 0.1f, 1e-6f);
    // Superior is up; anterior (-y in LPS) points back at the head; the patient's left is the user's right.
    const glm::vec3 up = apply(stageFromPlan, kSkull.centre() + glm::vec3(0, 0, 1)) - apply(stageFromPlan, kSkull.centre());
    const glm::vec3 anterior = apply(stageFromPlan, kSkull.centre() + glm::vec3(0, -1, 0)) - apply(stageFromPlan, kSkull.centre());
    const glm::vec3 left = apply(stageFromPlan, kSkull.centre() + glm::vec3(1, 0, 0)) - apply(stageFromPlan, kSkull.centre());
    EXPECT_NEAR(glm::dot(glm::normalize(up), glm::vec3(0, 1, 0)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::normalize(anterior), -ahead), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::normalize(left), glm::cross(ahead, glm::vec3(0, 1, 0))), 1.0f, 1e-5f);
  }
}

TEST(WorldPlacement, AnEyeLookingAtTheSkullSeesItsMiddleInTheMiddle) {
  const glm::mat4 head = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.6f, 0.0f));
  const glm::mat4 stageFromPlan = placeInFrontOf(head, kSkull);
  // An eye at the head, turned to look straight at the skull's middle, with a symmetric 90 degree view.
  const glm::vec3 middle = apply(stageFromPlan, kSkull.centre());
  const glm::mat4 stageFromEye = glm::inverse(glm::lookAtRH(glm::vec3(0.0f, 1.6f, 0.0f), middle, glm::vec3(0, 1, 0)));
  const XrFovf fov{-glm::radians(45.0f), glm::radians(45.0f), glm::radians(45.0f), -glm::radians(45.0f)};
  const render::CameraView camera = eyeView(stageFromEye, fov, stageFromPlan);
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(kSkull.centre(), 1.0f);
  EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-5f);
  EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-5f);
  EXPECT_GT(clip.z / clip.w, 0.0f);  // in front of the near plane, inside the depth range
  EXPECT_LT(clip.z / clip.w, 1.0f);
  // The skull's top is above its middle in the picture (clip y up; the viewport flips it).
  const glm::vec4 top = camera.projection * camera.view * glm::vec4(kSkull.centre() + glm::vec3(0, 0, 80), 1.0f);
  EXPECT_GT(top.y / top.w, 0.1f);
}

}  // namespace
}  // namespace calvaria::xr
