#pragma once
// The desktop viewer's panel (Dear ImGui): the six views, orthographic, fit; each object's visibility
// and opacity; the section plane. It edits the scene and the camera in place.

#include "calvaria/scene/camera.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::app {

struct ViewerPanelState {
  bool section = false;
  int sectionAxis = 0;          // 0 x (left-right), 1 y (front-back), 2 z (up-down)
  float sectionOffset = 0.0f;   // mm from the scene's centre along the axis
  double frameMilliseconds = 0.0;
};

// Between ImGui::NewFrame() and ImGui::Render().
void drawViewerPanel(render::Scene& scene, render::OrbitCamera& camera, const render::Bounds& bounds, float aspect,
                     ViewerPanelState& state);

}  // namespace calvaria::app
