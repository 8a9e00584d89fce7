#include "calvaria/planning/volume/volume_slice.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

// The eight corners of the volume's voxel-centre box, in LPS.
std::array<Eigen::Vector3d, 8> corners(const Volume& volume) {
  std::array<Eigen::Vector3d, 8> result;
  for (int c = 0; c < 8; ++c)
    result[c] = volume.position(Eigen::Vector3d((c & 1) ? volume.size[0] - 1 : 0, (c & 2) ? volume.size[1] - 1 : 0,
                                                (c & 4) ? volume.size[2] - 1 : 0));
  return result;
}

Eigen::Vector3d middle(const Volume& volume) {
  return volume.position(0.5 * Eigen::Vector3d(volume.size[0] - 1, volume.size[1] - 1, volume.size[2] - 1));
}

// The plane's extent: the volume's corners projected on its right and down directions, around its centre.
void fitExtent(const Volume& volume, SlicePlane& plane) {
  double x = 1.0, y = 1.0;
  for (const Eigen::Vector3d& c : corners(volume)) {
    x = std::max(x, std::abs((c - plane.centre).dot(plane.right)));
    y = std::max(y, std::abs((c - plane.centre).dot(plane.down)));
  }
  plane.halfWidthMm = x;
  plane.halfHeightMm = y;
}

int patientAxis(SliceAxis axis) { return axis == SliceAxis::Sagittal ? 0 : axis == SliceAxis::Coronal ? 1 : 2; }

}  // namespace

Eigen::Vector3d SlicePlane::normal() const { return right.cross(down); }

SlicePlane standardSlice(const Volume& volume, SliceAxis axis, double positionMm) {
  SlicePlane plane;
  plane.centre = middle(volume);
  switch (axis) {
    case SliceAxis::Axial: plane.right = Eigen::Vector3d::UnitX(), plane.down = Eigen::Vector3d::UnitY(); break;
    case SliceAxis::Coronal: plane.right = Eigen::Vector3d::UnitX(), plane.down = -Eigen::Vector3d::UnitZ(); break;
    case SliceAxis::Sagittal: plane.right = Eigen::Vector3d::UnitY(), plane.down = -Eigen::Vector3d::UnitZ(); break;
  }
  plane.centre[patientAxis(axis)] = positionMm;
  fitExtent(volume, plane);
  return plane;
}

SlicePlane middleSlice(const Volume& volume, SliceAxis axis) {
  return standardSlice(volume, axis, middle(volume)[patientAxis(axis)]);
}

SlicePlane obliqueSlice(const Volume& volume, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  if (!normal.allFinite() || normal.norm() < 1e-9 || !point.allFinite()) throw Error("an oblique slice needs a finite point and normal");
  const Eigen::Vector3d n = normal.normalized();
  SlicePlane plane;
  // The in-plane direction nearest LPS +x (the axial picture's right), else nearest +y.
  Eigen::Vector3d right = Eigen::Vector3d::UnitX() - n.x() * n;
  if (right.norm() < 0.3) right = Eigen::Vector3d::UnitY() - n.y() * n;
  plane.right = right.normalized();
  plane.down = n.cross(plane.right);  // so that right × down = n
  // Centred where the volume's middle projects onto the plane.
  const Eigen::Vector3d m = middle(volume);
  plane.centre = m - (m - point).dot(n) * n;
  fitExtent(volume, plane);
  return plane;
}

std::pair<double, double> sliceRange(const Volume& volume, SliceAxis axis) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Eigen::Vector3d& c : corners(volume)) {
    low = std::min(low, c[patientAxis(axis)]);
    high = std::max(high, c[patientAxis(axis)]);
  }
  return {low, high};
}

double sliceStep(const Volume& volume, SliceAxis axis) {
  // The voxel axis most nearly along the patient axis gives the step.
  const Eigen::Matrix3d steps = volume.voxelToPatient();
  int best = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(volume.direction(patientAxis(axis), a)) > std::abs(volume.direction(patientAxis(axis), best))) best = a;
  return std::abs(steps(patientAxis(axis), best));
}

std::optional<SliceAxis> sliceAxisNamed(const std::string& name) {
  if (name == "axial") return SliceAxis::Axial;
  if (name == "coronal") return SliceAxis::Coronal;
  if (name == "sagittal") return SliceAxis::Sagittal;
  return std::nullopt;
}

std::string sliceAxisName(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::Axial: return "axial";
    case SliceAxis::Coronal: return "coronal";
    case SliceAxis::Sagittal: return "sagittal";
  }
  return "axial";
}

std::optional<double> sampleVolume(const Volume& volume, const Eigen::Vector3d& point) {
  const Eigen::Vector3d ijk = volume.voxelToPatient().inverse() * (point - volume.origin);
  int base[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double last = volume.size[a] - 1;
    if (!(ijk[a] >= -1e-9 && ijk[a] <= last + 1e-9)) return std::nullopt;
    const double x = std::clamp(ijk[a], 0.0, last);
    base[a] = std::min(static_cast<int>(std::floor(x)), std::max(0, volume.size[a] - 2));
    f[a] = volume.size[a] == 1 ? 0.0 : x - base[a];
  }
  double value = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int d[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
    double w = 1.0;
    for (int a = 0; a < 3; ++a) w *= d[a] ? f[a] : 1.0 - f[a];
    if (w > 0.0) value += w * volume.value(base[0] + d[0], base[1] + d[1], base[2] + d[2]);
  }
  return value;
}

SliceImage sampleSlice(const Volume& volume, const SlicePlane& plane, int width, int height) {
  if (width < 1 || height < 1) throw Error("a slice picture needs at least one pixel");
  SliceImage image;
  image.width = width;
  image.height = height;
  image.values.resize(static_cast<std::size_t>(width) * height);
  for (int row = 0; row < height; ++row)
    for (int column = 0; column < width; ++column) {
      // Pixel centres over the plane's extent.
      const double x = ((column + 0.5) / width * 2.0 - 1.0) * plane.halfWidthMm;
      const double y = ((row + 0.5) / height * 2.0 - 1.0) * plane.halfHeightMm;
      const auto v = sampleVolume(volume, plane.point(x, y));
      image.values[static_cast<std::size_t>(row) * width + column] = v ? static_cast<float>(*v) : std::nanf("");
    }
  return image;
}

double DisplayWindow::grey(double value) const {
  return std::clamp((value - (centre - 0.5 * width)) / std::max(width, 1e-9), 0.0, 1.0);
}

DisplayWindow boneWindow() { return {500.0, 2000.0, "bone"}; }
DisplayWindow softTissueWindow() { return {40.0, 400.0, "soft tissue"}; }
DisplayWindow brainWindow() { return {40.0, 80.0, "brain"}; }
DisplayWindow maskWindow() { return {0.5, 1.0, "mask"}; }

DisplayWindow defaultWindow(const Volume& volume) {
  if (volume.units == VoxelUnits::Hounsfield) return boneWindow();
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t v = 0; v < volume.voxelCount(); ++v) {
    const double x = volume.value(v);
    low = std::min(low, x);
    high = std::max(high, x);
  }
  if (!(high > low)) return maskWindow();
  return {0.5 * (low + high), high - low, "full range"};
}

}  // namespace calvaria
