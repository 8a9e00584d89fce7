#pragma once
// What the NRRD readers (plain volumes and 3D Slicer's segmentations) share: teem's error text and the
// grid of a loaded NRRD in LPS.

#include <teem/nrrd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "calvaria/planning/volume/volume.hpp"

namespace calvaria::detail {

using NrrdPointer = std::unique_ptr<Nrrd, Nrrd* (*)(Nrrd*)>;

// The file loaded by teem; throws FileError with teem's innermost complaint.
NrrdPointer loadNrrd(const std::filesystem::path& path);

// Size, spacing, origin and direction of the three spatial axes starting at `firstAxis` (1 when axis 0
// lists layers or components), turned into LPS. No voxel data.
Volume nrrdGrid(const Nrrd& nrrd, int firstAxis, const std::filesystem::path& path);

ScalarType nrrdScalarType(int nrrdType, const std::filesystem::path& path);

}  // namespace calvaria::detail
