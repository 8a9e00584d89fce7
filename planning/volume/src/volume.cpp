#include "calvaria/planning/volume/volume.hpp"

#include <cmath>
#include <cstring>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

template <typename T>
double read(const std::byte* data, std::size_t voxel) {
  T value;
  std::memcpy(&value, data + voxel * sizeof(T), sizeof(T));
  return static_cast<double>(value);
}

}  // namespace

std::size_t bytesPerVoxel(ScalarType type) {
  switch (type) {
    case ScalarType::Int8: case ScalarType::UInt8: return 1;
    case ScalarType::Int16: case ScalarType::UInt16: return 2;
    case ScalarType::Int32: case ScalarType::UInt32: case ScalarType::Float32: return 4;
    case ScalarType::Float64: return 8;
  }
  return 0;
}

std::string scalarTypeName(ScalarType type) {
  switch (type) {
    case ScalarType::Int8: return "int8";
    case ScalarType::UInt8: return "uint8";
    case ScalarType::Int16: return "int16";
    case ScalarType::UInt16: return "uint16";
    case ScalarType::Int32: return "int32";
    case ScalarType::UInt32: return "uint32";
    case ScalarType::Float32: return "float32";
    case ScalarType::Float64: return "float64";
  }
  return "unknown";
}

double Volume::value(std::size_t voxel) const {
  const std::byte* p = data.data();
  switch (type) {
    case ScalarType::Int8: return read<std::int8_t>(p, voxel);
    case ScalarType::UInt8: return read<std::uint8_t>(p, voxel);
    case ScalarType::Int16: return read<std::int16_t>(p, voxel);
    case ScalarType::UInt16: return read<std::uint16_t>(p, voxel);
    case ScalarType::Int32: return read<std::int32_t>(p, voxel);
    case ScalarType::UInt32: return read<std::uint32_t>(p, voxel);
    case ScalarType::Float32: return read<float>(p, voxel);
    case ScalarType::Float64: return read<double>(p, voxel);
  }
  return 0.0;
}

std::vector<double> voxelValues(const Volume& volume) {
  std::vector<double> values(volume.voxelCount());
  for (std::size_t v = 0; v < values.size(); ++v) values[v] = volume.value(v);
  return values;
}

double defaultBoneThreshold(const Volume& volume) {
  return volume.units == VoxelUnits::Hounsfield ? kBoneThresholdHu : kMaskThreshold;
}

void validateVolume(const Volume& volume, const std::string& source) {
  for (int a = 0; a < 3; ++a)
    if (volume.size[a] <= 0)
      throw FileError(source, "axis " + std::to_string(a) + " has " + std::to_string(volume.size[a]) + " voxels");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(volume.spacing[a]) || volume.spacing[a] <= 0.0)
      throw FileError(source, "spacing of axis " + std::to_string(a) + " is not a positive finite number");
  if (!volume.origin.allFinite()) throw FileError(source, "the origin is not finite");
  if (!volume.direction.allFinite() ||
      !(volume.direction.transpose() * volume.direction).isApprox(Eigen::Matrix3d::Identity(), 1e-4))
    throw FileError(source, "the axis directions are not orthonormal");
  const std::size_t expected = volume.voxelCount() * bytesPerVoxel(volume.type);
  if (volume.data.size() != expected)
    throw FileError(source, "expected " + std::to_string(expected) + " bytes of voxel data, found " +
                                std::to_string(volume.data.size()) + " (truncated)");
  if (volume.type == ScalarType::Float32 || volume.type == ScalarType::Float64)
    for (std::size_t v = 0; v < volume.voxelCount(); ++v)
      if (!std::isfinite(volume.value(v))) throw FileError(source, "voxel " + std::to_string(v) + " is NaN or infinite");
}

}  // namespace calvaria
