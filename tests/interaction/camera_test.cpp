// The orbit camera: the anatomical views look from the named side of the patient (LPS), fitting keeps
// the scene in view, and orbit, pan and zoom move the eye as a user expects. Tolerances in mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "calvaria/scene/camera.hpp"
#include "calvaria/interaction/pointer_ray.hpp"

namespace calvaria::render {
namespace {

Bounds box() { return {glm::vec3(-50.0f, -60.0f, -40.0f), glm::vec3(50.0f, 60.0f, 80.0f)}; }

TEST(OrbitCamera, AnatomicalViewsPutTheEyeOnTheNamedSide) {
  // LPS: the anterior side is -y, the left +x, the superior +z.
  const std::pair<AnatomicalView, glm::vec3> sides[] = {
      {AnatomicalView::Anterior, {0, -1, 0}}, {AnatomicalView::Posterior, {0, 1, 0}}, {AnatomicalView::Left, {1, 0, 0}},
      {AnatomicalView::Right, {-1, 0, 0}},    {AnatomicalView::Superior, {0, 0, 1}},  {AnatomicalView::Inferior, {0, 0, -1}}};
  for (const auto& [view, side] : sides) {
    OrbitCamera camera;
    camera.setView(view);
    camera.fitTo(box());
    const glm::vec3 fromPivot = glm::normalize(camera.eye() - camera.pivot());
    EXPECT_NEAR(glm::dot(fromPivot, side), 1.0f, 1e-5f) << anatomicalViewName(view);
    EXPECT_EQ(anatomicalViewNamed(anatomicalViewName(view)), view);
  }
  EXPECT_FALSE(anatomicalViewNamed("lateral"));
}

TEST(OrbitCamera, FittingKeepsTheWholeBoxInViewAndFillsIt) {
  OrbitCamera camera;
  camera.setView(AnatomicalView::Left);
  camera.fitTo(box(), 4.0f / 3.0f);
  const CameraView view = camera.cameraView(4.0f / 3.0f);
  float widest = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? 50.0f : -50.0f, (corner & 2) ? 60.0f : -60.0f, (corner & 4) ? 80.0f : -40.0f);
    const glm::vec4 clip = view.projection * view.view * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    EXPECT_LE(std::abs(ndc.x), 1.0f);
    EXPECT_LE(std::abs(ndc.y), 1.0f);
    widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
    EXPECT_GT(ndc.z, 0.0f);  // Vulkan depth 0..1: in front of the near plane...
    EXPECT_LT(ndc.z, 1.0f);  // ...and before the far one
  }
  // The nearest corner touches the 5 % margin.
  EXPECT_NEAR(widest, 1.0f / 1.05f, 1e-3f);
}

TEST(OrbitCamera, OrbitPanAndZoomMoveTheEyeAsExpected) {
  OrbitCamera camera;
  camera.setView(AnatomicalView::Anterior);
  camera.fitTo(box());
  const float distance = camera.distance();
  const glm::vec3 pivot = camera.pivot();
  camera.orbit(glm::radians(90.0f), 0.0f);  // a quarter turn about the vertical: now from a side
  EXPECT_NEAR(glm::length(camera.eye() - camera.pivot()), distance, 1e-3f);
  EXPECT_NEAR(std::abs(glm::normalize(camera.eye() - pivot).x), 1.0f, 1e-5f);
  camera.pan(glm::vec2(0.0f, 10.0f));  // up in the picture: up in the patient (+z)
  EXPECT_NEAR(camera.pivot().z - pivot.z, 10.0f, 1e-4f);
  camera.zoom(2.0f);
  EXPECT_NEAR(camera.distance(), distance / 2.0f, 1e-3f);
}

// Where a world point is drawn, in normalised device coordinates.
glm::vec2 drawnAt(const OrbitCamera& camera, const glm::vec3& point) {
  const CameraView view = camera.cameraView(4.0f / 3.0f);
  const glm::vec4 clip = view.projection * view.view * glm::vec4(point, 1.0f);
  return glm::vec2(clip) / clip.w;
}

TEST(OrbitCamera, OrbitingAndZoomingAboutAPickedPointKeepItWhereItIsDrawn) {
  for (const bool orthographic : {false, true}) {
    OrbitCamera camera;
    camera.setView(AnatomicalView::Left);
    camera.fitTo(box());
    camera.setOrthographic(orthographic);
    const glm::vec3 picked(50.0f, -30.0f, 60.0f);  // on the box's left face, up and forward of the pivot
    const glm::vec2 before = drawnAt(camera, picked);
    const float distanceToPicked = glm::length(camera.eye() - picked);
    camera.orbitAbout(picked, 0.4f, -0.25f);
    EXPECT_NEAR(glm::length(drawnAt(camera, picked) - before), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(camera.eye() - picked), distanceToPicked, 1e-3f);  // the eye circled it
    camera.zoomToward(picked, 2.0f);
    EXPECT_NEAR(glm::length(drawnAt(camera, picked) - before), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(camera.eye() - picked), 0.5f * distanceToPicked, 1e-3f);
  }
}

TEST(OrbitCamera, OrthographicKeepsThePivotSizeOfPerspective) {
  OrbitCamera camera;
  camera.setView(AnatomicalView::Anterior);
  camera.fitTo(box());
  const auto heightAtPivot = [&](bool orthographic) {
    camera.setOrthographic(orthographic);
    const CameraView view = camera.cameraView(1.0f);
    const glm::vec4 a = view.projection * view.view * glm::vec4(camera.pivot(), 1.0f);
    const glm::vec4 b = view.projection * view.view * glm::vec4(camera.pivot() + glm::vec3(0.0f, 0.0f, 10.0f), 1.0f);
    return b.y / b.w - a.y / a.w;
  };
  EXPECT_NEAR(heightAtPivot(true), heightAtPivot(false), 1e-4f);
}

}  // namespace
}  // namespace calvaria::render

namespace calvaria::render {
namespace {

// The pointer's ray through a pixel passes through the world point drawn at that pixel, for
// perspective and orthographic cameras; the centre pixel's ray through the pivot.
TEST(PointerRay, TheRayThroughAPixelMeetsThePointDrawnThere) {
  OrbitCamera camera;
  camera.setView(AnatomicalView::Left);
  camera.fitTo(Bounds{glm::vec3(-60.0f, -90.0f, 0.0f), glm::vec3(60.0f, 90.0f, 200.0f)}, 4.0f / 3.0f);
  camera.orbit(0.4f, -0.2f);
  for (const bool orthographic : {false, true}) {
    camera.setOrthographic(orthographic);
    const CameraView view = camera.cameraView(4.0f / 3.0f);
    const auto centre = interaction::rayThroughPixel(view, 320.0, 240.0, 640, 480);
    const Eigen::Vector3d pivot(camera.pivot().x, camera.pivot().y, camera.pivot().z);
    EXPECT_NEAR((pivot - centre.origin).cross(centre.direction).norm(), 0.0, 1e-3) << "orthographic " << orthographic;
    // A point of the skull's box, projected to its pixel, and the ray through that pixel.
    const glm::vec4 world(40.0f, -70.0f, 150.0f, 1.0f);
    const glm::vec4 clip = view.projection * view.view * world;
    const double x = (clip.x / clip.w + 1.0) * 0.5 * 640.0, y = (1.0 - clip.y / clip.w) * 0.5 * 480.0;
    const auto ray = interaction::rayThroughPixel(view, x, y, 640, 480);
    const Eigen::Vector3d point(world.x, world.y, world.z);
    EXPECT_NEAR((point - ray.origin).cross(ray.direction).norm(), 0.0, 1e-3) << "orthographic " << orthographic;
    EXPECT_GT((point - ray.origin).dot(ray.direction), 0.0);  // in front of the camera
  }
}

}  // namespace
}  // namespace calvaria::render
