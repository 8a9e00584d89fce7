// Slices through a CT: where they lie in LPS, which way the picture faces, what they sample.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/volume_slice.hpp"

namespace calvaria {
namespace {

Volume headCt() {
  Volume ct = readVolume(std::filesystem::path(CALVARIA_ASSETS) / "ct" / "headsq.mhd");
  ct.origin = Eigen::Vector3d(-100, -110, -60);
  return ct;
}

TEST(VolumeSlice, PicturesFaceAsRadiologistsReadThem) {
  const Volume ct = headCt();
  const SlicePlane axial = middleSlice(ct, SliceAxis::Axial);
  const SlicePlane coronal = middleSlice(ct, SliceAxis::Coronal);
  const SlicePlane sagittal = middleSlice(ct, SliceAxis::Sagittal);
  // Axial from the feet: the patient's left (LPS +x) to the picture's right, posterior down.
  EXPECT_EQ(axial.right, Eigen::Vector3d::UnitX());
  EXPECT_EQ(axial.down, Eigen::Vector3d::UnitY());
  EXPECT_EQ(axial.normal(), Eigen::Vector3d::UnitZ());
  // Coronal from the front: the patient's left to the right, superior up.
  EXPECT_EQ(coronal.right, Eigen::Vector3d::UnitX());
  EXPECT_EQ(coronal.down, -Eigen::Vector3d::UnitZ());
  // Sagittal from the left: posterior to the right (anterior on the left), superior up.
  EXPECT_EQ(sagittal.right, Eigen::Vector3d::UnitY());
  EXPECT_EQ(sagittal.down, -Eigen::Vector3d::UnitZ());
  // The middle slices pass through the volume's middle and cover it: 64 voxels of 3.2 mm, 93 of 1.5 mm.
  const Eigen::Vector3d middle(-100 + 31.5 * 3.2, -110 + 31.5 * 3.2, -60 + 46 * 1.5);
  EXPECT_LT((axial.centre - middle).norm(), 1e-9);
  EXPECT_NEAR(axial.halfWidthMm, 31.5 * 3.2, 1e-9);
  EXPECT_NEAR(coronal.halfHeightMm, 46 * 1.5, 1e-9);
  const auto [low, high] = sliceRange(ct, SliceAxis::Axial);
  EXPECT_NEAR(low, -60.0, 1e-9);
  EXPECT_NEAR(high, -60.0 + 92 * 1.5, 1e-9);
  EXPECT_NEAR(sliceStep(ct, SliceAxis::Axial), 1.5, 1e-12);
  EXPECT_NEAR(sliceStep(ct, SliceAxis::Sagittal), 3.2, 1e-12);
}

TEST(VolumeSlice, SamplingIsTrilinearInLpsWhateverTheVolumeDirection) {
  Volume ct = headCt();
  ct.direction = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  // At a voxel centre, the voxel; half-way between two, their mean; outside, nothing.
  EXPECT_DOUBLE_EQ(*sampleVolume(ct, ct.position(Eigen::Vector3d(20, 30, 40))), ct.value(20, 30, 40));
  EXPECT_NEAR(*sampleVolume(ct, ct.position(Eigen::Vector3d(20.5, 30, 40))), 0.5 * (ct.value(20, 30, 40) + ct.value(21, 30, 40)),
              1e-9);
  EXPECT_FALSE(sampleVolume(ct, ct.position(Eigen::Vector3d(-1, 30, 40))).has_value());
  EXPECT_FALSE(sampleVolume(ct, ct.position(Eigen::Vector3d(20, 30, 92.5))).has_value());
  // A sampled axial slice holds, at each pixel, the value at that pixel's LPS point.
  const SlicePlane plane = middleSlice(ct, SliceAxis::Axial);
  const SliceImage image = sampleSlice(ct, plane, 40, 30);
  int inside = 0;
  for (int row = 0; row < 30; row += 7)
    for (int column = 0; column < 40; column += 5) {
      const double x = ((column + 0.5) / 40 * 2 - 1) * plane.halfWidthMm, y = ((row + 0.5) / 30 * 2 - 1) * plane.halfHeightMm;
      const auto expected = sampleVolume(ct, plane.point(x, y));
      const float got = image.values[row * 40 + column];
      if (expected) {
        ++inside;
        EXPECT_NEAR(got, *expected, 1e-3);
      } else {
        EXPECT_TRUE(std::isnan(got));
      }
    }
  EXPECT_GT(inside, 10);
}

TEST(VolumeSlice, AnObliqueSliceLiesInItsPlane) {
  const Volume ct = headCt();
  const Eigen::Vector3d point(10, -20, 5), normal = Eigen::Vector3d(0.2, 0.5, 1).normalized();
  const SlicePlane plane = obliqueSlice(ct, point, normal);
  EXPECT_LT((plane.normal() - normal).norm(), 1e-12);
  EXPECT_NEAR(plane.right.norm(), 1.0, 1e-12);
  EXPECT_NEAR(plane.right.dot(plane.down), 0.0, 1e-12);
  EXPECT_NEAR((plane.centre - point).dot(normal), 0.0, 1e-9);
  EXPECT_NEAR((plane.point(30, -12) - point).dot(normal), 0.0, 1e-9);
  EXPECT_GT(plane.right.x(), 0.9);  // as near the axial's right as the plane allows
  // A plane nearly normal to L-R (sagittal-like) takes posterior as its right.
  const SlicePlane side = obliqueSlice(ct, point, Eigen::Vector3d(1, 0.1, 0));
  EXPECT_GT(side.right.y(), 0.9);
}

TEST(VolumeSlice, WindowsTurnHounsfieldUnitsIntoGrey) {
  const DisplayWindow bone = boneWindow();
  EXPECT_DOUBLE_EQ(bone.grey(500), 0.5);
  EXPECT_DOUBLE_EQ(bone.grey(-500), 0.0);
  EXPECT_DOUBLE_EQ(bone.grey(1500), 1.0);
  EXPECT_DOUBLE_EQ(bone.grey(-1000), 0.0);
  EXPECT_DOUBLE_EQ(softTissueWindow().grey(40), 0.5);
  Volume ct = headCt();
  EXPECT_EQ(defaultWindow(ct).name, "full range");  // stored as HU + 1024, not known to be HU
  ct.units = VoxelUnits::Hounsfield;
  EXPECT_EQ(defaultWindow(ct).name, "bone");
}

}  // namespace
}  // namespace calvaria
