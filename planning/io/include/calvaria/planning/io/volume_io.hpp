#pragma once
// Reading and writing volumes. Read: DICOM series (a folder, a DICOMDIR or one file of a series; see
// dicom_series.hpp), NIfTI-1/2 (.nii, .nii.gz), NRRD (.nrrd, .nhdr; raw or gzip, through teem), 3D
// Slicer's segmentations (.seg.nrrd) and MetaImage (.mhd + data file, or .mha). Every reader returns
// patient LPS: RAS spaces (NIfTI's, some NRRDs') are flipped. Bad input throws FileError.
// Write: NRRD (gzip), NIfTI (.nii, .nii.gz) and MetaImage (.mha, or .mhd beside a .raw), atomically.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

struct VolumeReadOptions {
  std::string seriesUid{};   // DICOM: the series to read (empty: the CT series with the most slices)
  std::string segment{};     // a .seg.nrrd: the segment of this name, as a 0/1 mask
  std::optional<int> label{};  // a label map or .seg.nrrd: the voxels of this label, as a 0/1 mask
};

Volume readVolume(const std::filesystem::path& path, const VolumeReadOptions& options = {});

// Whether `path` names a volume one of the readers above takes (by its extension, or a DICOM folder or file).
bool isVolumePath(const std::filesystem::path& path);

Volume readNrrd(const std::filesystem::path& path);
Volume readMetaImage(const std::filesystem::path& path);
Volume readNifti(const std::filesystem::path& path);
bool isNiftiPath(const std::filesystem::path& path);  // .nii or .nii.gz

// By the file name: .nrrd, .nii, .nii.gz, .mha or .mhd. Throws FileError for any other.
void writeVolume(const std::filesystem::path& path, const Volume& volume);
void writeNrrd(const std::filesystem::path& path, const Volume& volume);     // gzip-encoded
void writeNifti(const std::filesystem::path& path, const Volume& volume);    // NIfTI-1, RAS as NIfTI is
void writeMetaImage(const std::filesystem::path& path, const Volume& volume);  // .mha, or .mhd with NAME.raw

// A voxel-for-voxel copy of `volume` as `type` (values rounded and clamped to the type's range), e.g.
// a CT as int16 HU for archiving.
Volume convertedTo(const Volume& volume, ScalarType type);

// A digest of what a volume holds: its grid (size, spacing, origin, direction), voxel type, units and
// voxels. A DICOM series hashes the same whatever its files are named or however they are sorted.
std::string sha256OfVolume(const Volume& volume);

// Voxels down to -500 or below are Hounsfield units (air is -1000 HU; masks and label maps are never
// negative): how a NIfTI, NRRD or MetaImage CT, which do not say, is told from a mask.
VoxelUnits inferredUnits(const Volume& volume);

// 3D Slicer segmentation (.seg.nrrd): its segments, as the file lists them.
struct SegmentationSegment {
  std::string name;
  int label = 1;  // the voxel value of the segment in its layer
  int layer = 0;  // the layer (several when segments overlap)
};
bool isSegmentationPath(const std::filesystem::path& path);  // .seg.nrrd
std::vector<SegmentationSegment> segmentationSegments(const std::filesystem::path& path);
// One segment as a 0/1 mask: by `options.segment` (its name) or `options.label` (its label value, in
// layer 0 unless the name says); with neither, the file's only segment. Throws FileError listing the
// segments when the choice is missing or matches none.
Volume readSegmentation(const std::filesystem::path& path, const VolumeReadOptions& options);

}  // namespace calvaria
