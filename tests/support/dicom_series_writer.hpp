#pragma once
// Writes a volume as a DICOM CT series with GDCM, one file per slice, the way scanners and archives do
// (and the ways they differ): for the tests and benchmarks that read series back.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/volume/volume.hpp"

namespace calvaria::test {

struct DicomWriteOptions {
  std::string seriesUid;                  // empty: a new UID
  std::string description = "Head CT";
  std::string modality = "CT";
  double rescaleIntercept = -1024.0;      // stored value = volume value - intercept (int16)
  bool topSliceFirst = false;             // file 1 holds the last slice (the head's top), as many scanners
  bool shuffledNames = false;             // file names say nothing about the order (random numbers)
  std::optional<int> skipSlice;           // leave this slice out (a missing slice)
  std::optional<int> skewSlice;           // move this slice 20 % of the spacing along the normal (uneven)
  std::optional<int> resizeSlice;         // write this slice half as wide (mixed sizes)
  double gantryTiltDegrees = 0.0;         // shear the positions along the column direction (gantry tilt)
  bool jpegLossless = false;              // JPEG lossless transfer syntax (a compressed archive)
  bool implicitVr = false;                // Implicit VR Little Endian (older scanners) instead of Explicit
  std::string prefix = "IM";              // file names: PREFIX0001 (no extension, as archives write them)
};

// The files written, in slice order. Throws std::runtime_error when GDCM cannot write.
std::vector<std::filesystem::path> writeDicomSeries(const Volume& volume, const std::filesystem::path& folder,
                                                    const DicomWriteOptions& options = {});

// A volume resampled (trilinear) onto a new grid of `size` voxels over the same extent.
Volume resampled(const Volume& volume, const std::array<int, 3>& size);

}  // namespace calvaria::test
