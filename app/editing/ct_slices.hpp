#pragma once
// The plan's CT shown as slices, as the desktop viewer and the headset both show it: which of the
// axial, coronal and sagittal slices are on, where each is, the window, and the bone threshold
// previewed on them. The desktop also lays out its 2D views here each frame.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <glm/glm.hpp>

#include "calvaria/planning/volume/volume.hpp"
#include "calvaria/planning/volume/volume_slice.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::app {

constexpr std::array<SliceAxis, 3> kSliceAxes{SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal};
// The window presets, in the order the panels list them; the last is a window set by hand.
inline constexpr const char* kWindowPresetNames[] = {"bone", "soft tissue", "brain", "full range", "custom"};

struct CtSlices {
  Volume grid;                                         // the CT's geometry (no voxels: those are on the GPU)
  std::shared_ptr<const render::VolumeImage> image;
  bool shown[3] = {false, false, false};               // in the 3D scene (or the room): axial, coronal, sagittal
  float position[3] = {0.0f, 0.0f, 0.0f};              // mm along S, P, L (LPS z, y, x)
  int preset = 0;                                      // an index of kWindowPresetNames
  DisplayWindow window;
  bool previewThreshold = false;  // tint what a threshold makes bone, before meshing
  float threshold = 300.0f;
  std::array<std::optional<glm::vec4>, 3> onScreen;    // the desktop's 2D views laid out this frame, in pixels
};

// The CT of `ct` (a volume, a DICOM folder) or, without it, of the plan among `inputs`; none when
// there is neither. `window` (bone, soft-tissue, brain, mask or CENTRE,WIDTH; empty: the volume's
// default) and `slices` (axial, coronal, sagittal or AXIS:MM, each shown from the start) as the
// command line gives them; Error for a bad one. The voxels go to the image; the grid keeps none.
// ctSlicesOf: of a volume read already.
CtSlices ctSlicesOf(Volume volume, const std::string& window = {}, const std::vector<std::string>& slices = {});
std::optional<CtSlices> openCtSlices(const std::vector<std::string>& inputs, const std::string& ct, const std::string& window,
                                     const std::vector<std::string>& slices);

void setWindowPreset(CtSlices& ct, int preset);  // not for "custom", which keeps the window

// The slice of axis `a` (0 axial, 1 coronal, 2 sagittal) where `ct` has it.
SlicePlane ctSlice(const CtSlices& ct, int a);
// The point where the three slices cross (LPS mm): the crosshair.
Eigen::Vector3d crosshairPoint(const CtSlices& ct);
// Moves the slices of the axes other than `except` (-1: all three) through `point`, within the volume.
void moveSlicesTo(CtSlices& ct, const Eigen::Vector3d& point, int except = -1);
// Where slice `a` would be to pass through `point`: its LPS component along the slice's axis.
double positionAlong(int a, const Eigen::Vector3d& point);
// Moves slice `a` to `positionMm`, within the volume.
void moveSlice(CtSlices& ct, int a, double positionMm);

// Into the frame's scene: the slices shown in 3D, the 2D views laid out this frame, and with the
// views the crosshair as a green ball.
void applyCtSlices(const CtSlices& ct, render::Scene& scene);

}  // namespace calvaria::app
