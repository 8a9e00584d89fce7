// The iso-surface is closed and consistently oriented on every input, and measures what it should.
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_from_volume.hpp"
#include "calvaria/planning/mesh_topology.hpp"
#include "calvaria/planning/volume_io.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

double ballVolumeMm3(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

MeshFromVolumeOptions withIso(double iso, bool largestOnly = false, double minVolume = 0.0) {
  MeshFromVolumeOptions options;
  options.iso = iso;
  options.largestComponentOnly = largestOnly;
  options.minComponentVolume = minVolume;
  return options;
}

TEST(MeshFromVolume, BallIsClosedAndWithinOnePercentOfItsVolume) {
  // A 15 mm ball sampled at 1 mm: linear interpolation of the distance puts vertices on the sphere to
  // within a fraction of a voxel; volume within 1 %, every vertex within 0.1 mm of the sphere.
  const double r = 15.0;
  const Eigen::Vector3d centre(20.3, 20.1, 19.7);
  const Volume volume = testing::ballVolume(r, Eigen::Vector3d::Ones(), {40, 40, 40}, centre);
  const MeshFromVolumeResult result = meshFromVolume(volume, withIso(0.0));
  const MeshStatistics stats = meshStatistics(result.mesh);
  EXPECT_TRUE(stats.watertight);
  EXPECT_EQ(stats.components, 1);
  EXPECT_NEAR(stats.volume, ballVolumeMm3(r), 0.01 * ballVolumeMm3(r));
  for (Eigen::Index v = 0; v < result.mesh.V.rows(); ++v)
    EXPECT_NEAR((result.mesh.V.row(v).transpose() - centre).norm(), r, 0.1);
}

TEST(MeshFromVolume, AnisotropicMirroredGridsStillPointOutward) {
  // 0.7 x 1.3 x 2.1 mm voxels and an i axis that runs towards -x (a mirroring direction matrix).
  const double r = 12.0;
  Volume volume = testing::ballVolume(r, Eigen::Vector3d(0.7, 1.3, 2.1), {40, 24, 16}, Eigen::Vector3d(14, 15.6, 16.8));
  volume.direction = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const MeshStatistics stats = meshStatistics(meshFromVolume(volume, withIso(0.0)).mesh);
  EXPECT_TRUE(stats.watertight);
  EXPECT_NEAR(stats.volume, ballVolumeMm3(r), 0.02 * ballVolumeMm3(r));
}

TEST(MeshFromVolume, BoneTouchingTheBorderIsClosed) {
  // Every voxel inside: the surface is the box through the outer voxel centres, padded shut.
  Volume volume;
  volume.size = {5, 4, 3};
  volume.data.assign(volume.voxelCount(), std::byte{1});
  const MeshStatistics stats = meshStatistics(meshFromVolume(volume, withIso(0.5)).mesh);
  EXPECT_TRUE(stats.watertight);
  // Bounds reach half a voxel beyond the outer centres (the crossing is halfway to the padding).
  EXPECT_NEAR(stats.bounds.min.x(), -0.5, 1e-12);
  EXPECT_NEAR(stats.bounds.max.x(), 4.5, 1e-12);
}

TEST(MeshFromVolume, FragmentsAreDroppedByVolumeOrByRank) {
  // Two balls: 10 mm and 3 mm radius.
  Volume big = testing::ballVolume(10.0, Eigen::Vector3d::Ones(), {50, 26, 26}, Eigen::Vector3d(12, 12.5, 12.5));
  const Volume small = testing::ballVolume(3.0, Eigen::Vector3d::Ones(), {50, 26, 26}, Eigen::Vector3d(38, 12.5, 12.5));
  for (std::size_t v = 0; v < big.voxelCount(); ++v) {
    const float value = static_cast<float>(std::max(big.value(v), small.value(v)));
    std::memcpy(big.data.data() + v * sizeof(float), &value, sizeof(float));
  }
  EXPECT_EQ(meshStatistics(meshFromVolume(big, withIso(0.0)).mesh).components, 2);
  const MeshFromVolumeResult largest = meshFromVolume(big, withIso(0.0, true));
  EXPECT_EQ(largest.componentsFound, 2);
  EXPECT_EQ(largest.componentsKept, 1);
  EXPECT_NEAR(meshStatistics(largest.mesh).volume, ballVolumeMm3(10.0), 0.01 * ballVolumeMm3(10.0));
  // 200 mm³ lies between the small ball (113 mm³) and the big one (4189 mm³).
  const MeshFromVolumeResult filtered = meshFromVolume(big, withIso(0.0, false, 200.0));
  EXPECT_EQ(filtered.componentsKept, 1);
  EXPECT_THROW(meshFromVolume(big, withIso(0.0, false, 1e6)), Error);
}

TEST(MeshFromVolume, EmptySurfaceIsAnError) {
  Volume volume;
  volume.size = {3, 3, 3};
  volume.data.assign(volume.voxelCount(), std::byte{0});
  EXPECT_THROW(meshFromVolume(volume, withIso(0.5)), Error);
}

TEST(MeshFromVolume, BundledSkullMaskGivesAWatertightSkull) {
  // The mask holds about 430 cm³ of bone (assets/volumes/SOURCE.md); at iso 0.5 the closed surface of
  // its largest piece encloses that within 1 %.
  const Volume mask = readVolume(std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd");
  const MeshFromVolumeResult result = meshFromVolume(mask, withIso(0.5, true));
  const MeshStatistics stats = meshStatistics(result.mesh);
  EXPECT_TRUE(stats.watertight);
  EXPECT_EQ(stats.components, 1);
  EXPECT_EQ(stats.degenerateFaces, 0u);
  EXPECT_NEAR(stats.volume / 1000.0, 430.0, 4.3);
  // Size of an adult skull without mandible, in mm.
  EXPECT_GT(stats.bounds.size().x(), 120.0);
  EXPECT_GT(stats.bounds.size().y(), 170.0);
}

}  // namespace
}  // namespace calvaria
