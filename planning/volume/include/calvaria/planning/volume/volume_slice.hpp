#pragma once
// CT slices as a radiologist reads them: axial, coronal and sagittal planes through a volume, or an
// oblique one along any plane (a cutting plane, a template's plane), each with the picture's right and
// down directions in patient LPS, and window/level presets that turn HU into grey.
//
// Picture orientation follows the radiological convention: an axial slice is seen from the feet (the
// patient's right on the picture's left, anterior up), a coronal slice from the front (the patient's
// right on the left, superior up), a sagittal slice from the patient's left (anterior on the left,
// superior up).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

enum class SliceAxis { Axial, Coronal, Sagittal };

struct SlicePlane {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();     // mm, LPS: the picture's middle
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();     // the picture's +x, a unit vector
  Eigen::Vector3d down = Eigen::Vector3d::UnitY();      // the picture's +y (rows grow downward)
  double halfWidthMm = 100.0, halfHeightMm = 100.0;     // the extent drawn around the centre

  Eigen::Vector3d normal() const;  // right × down: toward the viewer's back (axial: superior)
  // The LPS point at picture coordinates (x, y) in mm from the centre, x right, y down.
  Eigen::Vector3d point(double x, double y) const { return centre + x * right + y * down; }
};

// The slice of `axis` through `volume` at `positionMm` along the patient axis it is normal to (axial:
// S, LPS z; coronal: P, LPS y; sagittal: L, LPS x), centred on the volume's middle and as large as
// the volume's extent in that plane.
SlicePlane standardSlice(const Volume& volume, SliceAxis axis, double positionMm);
// The slice through the volume's middle.
SlicePlane middleSlice(const Volume& volume, SliceAxis axis);

// The oblique slice in the plane through `point` with `normal`: its right is the in-plane direction
// nearest the patient's left (the axial's right), or posterior where the normal is near L-R. Sized to
// the volume's extent.
SlicePlane obliqueSlice(const Volume& volume, const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

// The range of positions along `axis` (mm) that the volume covers, for scrolling through its slices.
std::pair<double, double> sliceRange(const Volume& volume, SliceAxis axis);
// The distance between neighbouring slices along `axis`: one voxel step.
double sliceStep(const Volume& volume, SliceAxis axis);

std::optional<SliceAxis> sliceAxisNamed(const std::string& name);  // "axial", "coronal", "sagittal"
std::string sliceAxisName(SliceAxis axis);

// The value at an LPS point, trilinear between voxel centres; nullopt outside the volume.
std::optional<double> sampleVolume(const Volume& volume, const Eigen::Vector3d& point);

// A slice sampled on a `width` × `height` pixel grid over the plane's extent (row-major, top row
// first); NaN where the plane leaves the volume.
struct SliceImage {
  int width = 0, height = 0;
  std::vector<float> values;
};
SliceImage sampleSlice(const Volume& volume, const SlicePlane& plane, int width, int height);

// Window/level: values from centre - width/2 (black) to centre + width/2 (white).
struct DisplayWindow {
  double centre = 0.0, width = 1.0;
  std::string name;
  double grey(double value) const;  // 0..1
};
// The presets a surgeon expects: bone (L 500, W 2000), soft tissue (L 40, W 400), brain (L 40, W 80),
// and for a mask 0..1.
DisplayWindow boneWindow();
DisplayWindow softTissueWindow();
DisplayWindow brainWindow();
DisplayWindow maskWindow();
// The preset to open a volume with: bone for a CT in HU, the value range for anything else.
DisplayWindow defaultWindow(const Volume& volume);

}  // namespace calvaria
