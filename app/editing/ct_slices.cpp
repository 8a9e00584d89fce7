#include "ct_slices.hpp"

#include <algorithm>

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/interaction/slice_scene.hpp"
#include "calvaria/planning/common/error.hpp"
#include "slice_picture.hpp"

namespace calvaria::app {
namespace {

// LPS component each axis's position is along: axial S (z), coronal P (y), sagittal L (x).
constexpr int kPatientAxis[3] = {2, 1, 0};

}  // namespace

std::optional<CtSlices> openCtSlices(const std::vector<std::string>& inputs, const std::string& ctFile, const std::string& window,
                                     const std::vector<std::string>& slices) {
  std::optional<Volume> volume = ctOfInputs(inputs, ctFile);
  if (!volume) return std::nullopt;
  return ctSlicesOf(std::move(*volume), window, slices);
}

CtSlices ctSlicesOf(Volume volume, const std::string& window, const std::vector<std::string>& slices) {
  CtSlices ct;
  ct.image = interaction::volumeImage(volume);
  ct.window = parseWindow(window, volume);
  ct.threshold = float(defaultBoneThreshold(volume));
  ct.preset = int(std::size(kWindowPresetNames)) - 1;
  for (int p = 0; p + 1 < int(std::size(kWindowPresetNames)); ++p)
    if (ct.window.name == kWindowPresetNames[p]) ct.preset = p;
  volume.data = {};  // the voxels live on in the image (half floats); the grid is what the slices need
  ct.grid = std::move(volume);
  for (int a = 0; a < 3; ++a) ct.position[a] = float(middleSlice(ct.grid, kSliceAxes[a]).centre[kPatientAxis[a]]);
  for (const std::string& spec : slices) {
    const std::size_t colon = spec.find(':');
    const auto axis = sliceAxisNamed(spec.substr(0, colon));
    if (!axis) throw Error("--slice: '" + spec + "': expected axial, coronal or sagittal, with :MM or without");
    const int a = static_cast<int>(*axis);
    ct.shown[a] = true;
    if (colon != std::string::npos) ct.position[a] = float(parseSlice(spec, ct.grid, {}).centre[kPatientAxis[a]]);
  }
  return ct;
}

void setWindowPreset(CtSlices& ct, int preset) {
  if (preset == 0) ct.window = boneWindow();
  if (preset == 1) ct.window = softTissueWindow();
  if (preset == 2) ct.window = brainWindow();
  if (preset == 3) ct.window = defaultWindow(ct.grid);
  ct.preset = preset;
}

SlicePlane ctSlice(const CtSlices& ct, int a) { return standardSlice(ct.grid, kSliceAxes[a], ct.position[a]); }

Eigen::Vector3d crosshairPoint(const CtSlices& ct) {
  Eigen::Vector3d point;
  for (int a = 0; a < 3; ++a) point[kPatientAxis[a]] = ct.position[a];
  return point;
}

double positionAlong(int a, const Eigen::Vector3d& point) { return point[kPatientAxis[a]]; }

void moveSlice(CtSlices& ct, int a, double positionMm) {
  const auto [first, last] = sliceRange(ct.grid, kSliceAxes[a]);
  ct.position[a] = float(std::clamp(positionMm, first, last));
}

void moveSlicesTo(CtSlices& ct, const Eigen::Vector3d& point, int except) {
  for (int a = 0; a < 3; ++a)
    if (a != except) moveSlice(ct, a, positionAlong(a, point));
}

void applyCtSlices(const CtSlices& ct, render::Scene& scene) {
  scene.volume = ct.image;
  const std::optional<double> threshold = ct.previewThreshold ? std::optional<double>(ct.threshold) : std::nullopt;
  for (int a = 0; a < 3; ++a)
    if (ct.shown[a]) scene.slices.push_back(interaction::sceneSlice(ctSlice(ct, a), ct.window, threshold));
  bool anyView = false;
  for (int a = 0; a < 3; ++a) {
    if (!ct.onScreen[a]) continue;
    render::VolumeSlice view = interaction::sceneSlice(ctSlice(ct, a), ct.window, threshold);
    view.onScreen = ct.onScreen[a];
    scene.slices.push_back(view);
    anyView = true;
  }
  if (anyView) scene.markers.push_back({interaction::toGlm(crosshairPoint(ct)), {0.25f, 0.9f, 0.35f}, 2.0f});
}

}  // namespace calvaria::app
