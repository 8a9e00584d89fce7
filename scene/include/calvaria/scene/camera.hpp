#pragma once
// The orbit camera of the desktop viewer and of `calvaria render`: it circles a pivot at a distance,
// in perspective or orthographic projection, and knows the six standard anatomical views in LPS.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <string_view>

#include "calvaria/scene/scene.hpp"

namespace calvaria::render {

// The standard views, named by the side of the patient the camera looks at.
enum class AnatomicalView { Anterior, Posterior, Left, Right, Superior, Inferior };
std::string_view anatomicalViewName(AnatomicalView view);
std::optional<AnatomicalView> anatomicalViewNamed(std::string_view name);

struct Bounds {
  glm::vec3 min{0.0f}, max{0.0f};
  glm::vec3 centre() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};
Bounds sceneBounds(const Scene& scene);  // of the visible meshes, transforms applied (of the markers where there are none)

class OrbitCamera {
 public:
  // Looks at the patient's `view` side, with the head's top (or, from above and below, the face) up.
  void setView(AnatomicalView view);
  // Pivot at the centre of `bounds`, at the distance where the box, seen from the current direction,
  // just fits a picture of `aspect` (width / height) with a 5 % margin.
  void fitTo(const Bounds& bounds, float aspect = 4.0f / 3.0f);

  void orbit(float yawRadians, float pitchRadians);  // about the pivot: yaw about the view's up, pitch about its right
  void pan(const glm::vec2& millimetres);             // moves pivot and eye together, in the view plane
  void zoom(float factor);                            // distance (and orthographic height) times 1/factor
  // About the point picked under the mouse: the camera turns as orbit() turns it, and the pivot
  // turns about `centre` with it, so that `centre` stays where it is in the picture.
  void orbitAbout(const glm::vec3& centre, float yawRadians, float pitchRadians);
  // Toward the point under the mouse: eye and pivot move toward it, the distance times 1/factor,
  // and the point stays where it is in the picture.
  void zoomToward(const glm::vec3& point, float factor);

  void setOrthographic(bool orthographic) { orthographic_ = orthographic; }
  bool orthographic() const { return orthographic_; }
  void setFieldOfView(float verticalRadians) { fieldOfView_ = verticalRadians; }

  glm::vec3 eye() const;
  glm::vec3 pivot() const { return pivot_; }
  float distance() const { return distance_; }
  CameraView cameraView(float aspect) const;

 private:
  glm::vec3 pivot_{0.0f};
  float distance_ = 500.0f;
  float sceneRadius_ = 100.0f;                  // sets the depth range and the orthographic height
  glm::quat orientation_{1.0f, 0.0f, 0.0f, 0.0f};  // view to world: the camera looks down its -z
  float fieldOfView_ = glm::radians(30.0f);
  bool orthographic_ = false;
};

}  // namespace calvaria::render
