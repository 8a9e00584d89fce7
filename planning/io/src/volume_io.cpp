// Which reader or writer a volume's name calls for, and what every format shares: conversion between
// voxel types, the digest a plan records, and telling a CT in HU from a mask.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/dicom_series.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/sha256.hpp"
#include "calvaria/planning/io/volume_io.hpp"

namespace calvaria {
namespace {

template <typename T>
void storeAs(std::byte* target, double value) {
  T x;
  if constexpr (std::is_integral_v<T>) {
    const double lowest = static_cast<double>(std::numeric_limits<T>::lowest());
    const double highest = static_cast<double>(std::numeric_limits<T>::max());
    x = static_cast<T>(std::clamp(std::round(value), lowest, highest));
  } else {
    x = static_cast<T>(value);
  }
  std::memcpy(target, &x, sizeof(T));
}

}  // namespace

bool isVolumePath(const std::filesystem::path& path) {
  const std::string extension = lowerCaseExtension(path);
  return extension == ".nrrd" || extension == ".nhdr" || extension == ".mhd" || extension == ".mha" || isNiftiPath(path) ||
         isDicomPath(path);
}

Volume readVolume(const std::filesystem::path& path, const VolumeReadOptions& options) {
  const std::string extension = lowerCaseExtension(path);
  if (isDicomPath(path)) {
    if (options.label) throw FileError(path, "--label picks a segment of a label map; a DICOM series is a scan");
    return readDicomSeries(path, options.seriesUid);
  }
  if (!options.seriesUid.empty()) throw FileError(path, "a series is chosen in a DICOM folder; this is a single volume");
  if (isSegmentationPath(path)) return readSegmentation(path, options);
  if (!options.segment.empty()) throw FileError(path, "segments by name are read from a 3D Slicer .seg.nrrd");

  Volume volume;
  if (extension == ".nrrd" || extension == ".nhdr") volume = readNrrd(path);
  else if (extension == ".mhd" || extension == ".mha") volume = readMetaImage(path);
  else if (isNiftiPath(path)) volume = readNifti(path);
  else
    throw FileError(path, "unknown volume format '" + extension +
                              "' (expected a DICOM folder or file, .nii, .nii.gz, .nrrd, .nhdr, .seg.nrrd, .mhd or .mha)");
  if (options.label) {
    Volume mask = volume;
    mask.type = ScalarType::UInt8;
    mask.data.assign(volume.voxelCount(), std::byte{0});
    std::size_t inside = 0;
    for (std::size_t v = 0; v < volume.voxelCount(); ++v)
      if (volume.value(v) == *options.label) mask.data[v] = std::byte{1}, ++inside;
    if (inside == 0) throw FileError(path, "no voxel has label " + std::to_string(*options.label));
    return mask;
  }
  volume.units = inferredUnits(volume);
  return volume;
}

void writeVolume(const std::filesystem::path& path, const Volume& volume) {
  const std::string extension = lowerCaseExtension(path);
  if (isSegmentationPath(path)) throw FileError(path, "segmentations (.seg.nrrd) are read, not written; write .nrrd");
  if (extension == ".nrrd") return writeNrrd(path, volume);
  if (isNiftiPath(path)) return writeNifti(path, volume);
  if (extension == ".mha" || extension == ".mhd") return writeMetaImage(path, volume);
  throw FileError(path, "unknown volume format '" + extension + "' to write (expected .nrrd, .nii, .nii.gz, .mha or .mhd)");
}

Volume convertedTo(const Volume& volume, ScalarType type) {
  if (volume.type == type) return volume;
  Volume out = volume;
  out.type = type;
  out.data.resize(volume.voxelCount() * bytesPerVoxel(type));
  const std::size_t width = bytesPerVoxel(type);
  for (std::size_t v = 0; v < volume.voxelCount(); ++v) {
    std::byte* target = out.data.data() + v * width;
    const double x = volume.value(v);
    switch (type) {
      case ScalarType::Int8: storeAs<std::int8_t>(target, x); break;
      case ScalarType::UInt8: storeAs<std::uint8_t>(target, x); break;
      case ScalarType::Int16: storeAs<std::int16_t>(target, x); break;
      case ScalarType::UInt16: storeAs<std::uint16_t>(target, x); break;
      case ScalarType::Int32: storeAs<std::int32_t>(target, x); break;
      case ScalarType::UInt32: storeAs<std::uint32_t>(target, x); break;
      case ScalarType::Float32: storeAs<float>(target, x); break;
      case ScalarType::Float64: storeAs<double>(target, x); break;
    }
  }
  return out;
}

std::string sha256OfVolume(const Volume& volume) {
  std::ostringstream grid;
  grid.precision(17);
  grid << "calvaria volume 1\nsize " << volume.size[0] << ' ' << volume.size[1] << ' ' << volume.size[2] << "\nspacing "
       << volume.spacing.transpose() << "\norigin " << volume.origin.transpose() << "\ndirection";
  for (int i = 0; i < 9; ++i) grid << ' ' << volume.direction(i % 3, i / 3);
  grid << "\ntype " << scalarTypeName(volume.type) << "\nunits " << (volume.units == VoxelUnits::Hounsfield ? "HU" : "-") << '\n';
  const std::string text = grid.str();
  return sha256Hex({text, {reinterpret_cast<const char*>(volume.data.data()), volume.data.size()}});
}

VoxelUnits inferredUnits(const Volume& volume) {
  switch (volume.type) {
    case ScalarType::UInt8: case ScalarType::UInt16: case ScalarType::UInt32: return VoxelUnits::Unknown;
    default: break;
  }
  for (std::size_t v = 0; v < volume.voxelCount(); ++v)
    if (volume.value(v) <= -500.0) return VoxelUnits::Hounsfield;
  return VoxelUnits::Unknown;
}

}  // namespace calvaria
