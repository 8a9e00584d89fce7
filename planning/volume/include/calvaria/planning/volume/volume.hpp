#pragma once
// A 3D image (CT, segmentation mask) on a regular grid in patient LPS, with its scalar type kept.
//
// Voxel (i, j, k) sits at  origin + direction * (spacing ⊙ (i, j, k))  mm, where the columns of
// `direction` are the unit directions of the i, j and k axes. Voxel data is stored i fastest.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace calvaria {

enum class ScalarType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

// What the voxel values measure. A DICOM CT's rescaled values and a NIfTI CT are Hounsfield units; a
// mask, a label map or a file that does not say is Unknown (its values are taken as they are).
enum class VoxelUnits { Unknown, Hounsfield };

// Bone in a CT (HU): cortical bone is 700-2000 HU, cancellous 300-700, soft tissue below 100. 300 HU
// keeps the thin temporal squama and orbital walls that a higher threshold opens.
inline constexpr double kBoneThresholdHu = 300.0;
// A mask's inside is 1, its outside 0.
inline constexpr double kMaskThreshold = 0.5;

std::size_t bytesPerVoxel(ScalarType type);
std::string scalarTypeName(ScalarType type);

struct Volume {
  std::array<int, 3> size{0, 0, 0};                          // voxels along i, j, k
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();           // mm
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();            // mm, LPS, centre of voxel (0, 0, 0)
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();     // unit axis directions as columns
  ScalarType type = ScalarType::UInt8;
  VoxelUnits units = VoxelUnits::Unknown;
  std::vector<std::byte> data;                                 // voxelCount() * bytesPerVoxel(type)

  std::size_t voxelCount() const {
    return static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]) * static_cast<std::size_t>(size[2]);
  }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(size[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(size[0]) +
           static_cast<std::size_t>(i);
  }
  // The voxel value as a double, whatever the stored type.
  double value(std::size_t voxel) const;
  double value(int i, int j, int k) const { return value(index(i, j, k)); }

  // Continuous voxel coordinates to millimetres, LPS.
  Eigen::Vector3d position(const Eigen::Vector3d& ijk) const { return origin + direction * spacing.cwiseProduct(ijk); }
  // The affine part of position(): direction * diag(spacing).
  Eigen::Matrix3d voxelToPatient() const { return direction * spacing.asDiagonal(); }
};

// Every voxel value as double (#voxels, i fastest): algorithms read this once instead of switching on
// the type per voxel.
std::vector<double> voxelValues(const Volume& volume);

// The threshold that separates bone: kBoneThresholdHu for a CT in HU, kMaskThreshold otherwise.
double defaultBoneThreshold(const Volume& volume);

// Checks what every reader must guarantee: three positive sizes, positive finite spacing, an
// orthonormal direction matrix, data of the right length, finite values. Throws FileError naming `source`.
void validateVolume(const Volume& volume, const std::string& source);

}  // namespace calvaria
