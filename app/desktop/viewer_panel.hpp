#pragma once
// The desktop viewer's panel (Dear ImGui): the six views, orthographic, fit; each object's visibility
// and opacity; the section plane. It edits the scene and the camera in place.

#include <optional>

#include "calvaria/planning/volume/volume.hpp"
#include "calvaria/planning/volume/volume_slice.hpp"
#include "calvaria/scene/camera.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::app {

// The CT slices shown in the 3D scene: which of the three, where, and the window.
struct CtSlices {
  Volume grid;                                         // the CT's geometry (no voxels: those are on the GPU)
  std::shared_ptr<const render::VolumeImage> image;
  bool shown[3] = {false, false, false};               // axial, coronal, sagittal
  float position[3] = {0.0f, 0.0f, 0.0f};              // mm along S, P, L (LPS z, y, x)
  int preset = 0;                                      // bone, soft tissue, brain, the volume's range, custom
  DisplayWindow window;
  bool previewThreshold = false;  // tint what a threshold makes bone, before meshing
  float threshold = 300.0f;
};

// The scene's slices as `slices` says.
void applyCtSlices(const CtSlices& slices, render::Scene& scene);

struct ViewerPanelState {
  std::optional<CtSlices> ct;
  bool section = false;
  int sectionAxis = 0;          // 0 x (left-right), 1 y (front-back), 2 z (up-down)
  float sectionOffset = 0.0f;   // mm from the scene's centre along the axis
  double frameMilliseconds = 0.0;
};

// Between ImGui::NewFrame() and ImGui::Render(). With a CT, the panel's "CT slices" section chooses
// the slices (applyCtSlices puts them into the scene, with or without the panel).
void drawViewerPanel(render::Scene& scene, render::OrbitCamera& camera, const render::Bounds& bounds, float aspect,
                     ViewerPanelState& state);

}  // namespace calvaria::app
