#pragma once
// The viewer's three 2D slice views of the CT (axial, coronal, sagittal), as a radiology viewer shows
// them: each picture drawn by the renderer from the volume on the GPU, with the section curve of every
// mesh in its own colour, the patient's directions on its edges, and the crosshair where the other two
// slices cross it. The wheel over a view scrolls its slice; a click or a drag in a view puts the
// crosshair there and moves the other two slices to it; a click on the bone in 3D does the same.

#include <array>
#include <vector>

#include "calvaria/scene/scene.hpp"
#include "ct_slices.hpp"

namespace calvaria::app {

// A view's section curves, recomputed only when its slice or the scene's meshes change.
struct SectionCurveCache {
  std::vector<double> key;
  std::vector<render::Polyline> curves;
};

struct SliceViews {
  bool shown = false;
  std::array<SectionCurveCache, 3> curves;
};

// Between ImGui::NewFrame() and ImGui::Render(): the views' window, laid out at the bottom of a
// picture `pixelsWide` across and `pixelsHigh` high, into `ct.onScreen` (for applyCtSlices).
// `scene`: the meshes whose sections are drawn.
void drawSliceViews(CtSlices& ct, SliceViews& views, const render::Scene& scene, float pixelsWide, float pixelsHigh);

}  // namespace calvaria::app
