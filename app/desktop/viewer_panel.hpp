#pragma once
// The desktop viewer's panel (Dear ImGui): the six views, orthographic, fit; each object's visibility
// and opacity; the section plane. It edits the scene and the camera in place.

#include <optional>

#include "calvaria/scene/camera.hpp"
#include "calvaria/scene/scene.hpp"
#include "file_browser.hpp"
#include "slice_views.hpp"

namespace calvaria::app {

struct ViewerPanelState {
  std::optional<CtSlices> ct;
  SliceViews views;
  FileBrowserState browser;  // File ▸ Open
  std::string notice;        // what the last File ▸ Open or drop did
  bool section = false;
  int sectionAxis = 0;          // 0 x (left-right), 1 y (front-back), 2 z (up-down)
  float sectionOffset = 0.0f;   // mm from the scene's centre along the axis
  double frameMilliseconds = 0.0;
};

// Between ImGui::NewFrame() and ImGui::Render(). With a CT, the panel's "CT slices" section chooses
// the slices and shows the 2D views (applyCtSlices puts them into the frame's scene).
void drawViewerPanel(render::Scene& scene, render::OrbitCamera& camera, const render::Bounds& bounds, float aspect,
                     ViewerPanelState& state);

}  // namespace calvaria::app
