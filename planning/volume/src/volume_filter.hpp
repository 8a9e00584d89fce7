#pragma once
// Filters on volumes before surface extraction.

#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

// The volume convolved with a Gaussian of standard deviation `sigmaMm` (mm, per axis converted to
// voxels through the spacing), as float32. Separable, with the kernel cut at 3 sigma and edges
// clamped. A segmentation mask smoothed this way and cut at 0.5 gives a smooth surface instead of
// voxel stairs, with the enclosed volume nearly unchanged.
Volume gaussianSmoothed(const Volume& volume, double sigmaMm);

}  // namespace calvaria
