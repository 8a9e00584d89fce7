// The iso-surface is closed and consistently oriented on every input, and measures what it should.
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"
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

namespace calvaria {
namespace {

TEST(MeshFromVolume, SmoothingAMaskRemovesStairsAndKeepsTheBall) {
  // A binary 12 mm ball at 1 mm voxels: without smoothing, vertices sit on voxel stairs up to half a
  // voxel off the sphere; Gaussian smoothing (sigma 1 mm) then iso 0.5 brings the RMS distance to the
  // sphere under 0.15 mm. Smoothing moves a curved surface inward by about sigma²/r (0.08 mm here, a 2 %
  // volume loss), so the volume is asserted within 3 %.
  const double r = 12.0;
  const Eigen::Vector3d centre(15.2, 14.9, 15.1);
  const Volume ball = testing::ballVolume(r, Eigen::Vector3d::Ones(), {30, 30, 30}, centre);
  Volume mask = ball;
  mask.type = ScalarType::UInt8;
  mask.data.assign(mask.voxelCount(), std::byte{0});
  for (std::size_t v = 0; v < mask.voxelCount(); ++v)
    if (ball.value(v) > 0.0) mask.data[v] = std::byte{1};
  const auto rmsOffSphere = [&](const TriMesh& mesh) {
    double sum = 0.0;
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
      const double d = (mesh.V.row(v).transpose() - centre).norm() - r;
      sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(mesh.V.rows()));
  };
  MeshFromVolumeOptions options = withIso(0.5);
  const TriMesh stairs = meshFromVolume(mask, options).mesh;
  options.smoothingSigmaMm = 1.0;
  const TriMesh smooth = meshFromVolume(mask, options).mesh;
  EXPECT_TRUE(meshStatistics(smooth).watertight);
  EXPECT_LT(rmsOffSphere(smooth), 0.15);
  EXPECT_LT(rmsOffSphere(smooth), rmsOffSphere(stairs));
  EXPECT_NEAR(signedVolume(smooth), ballVolumeMm3(r), 0.03 * ballVolumeMm3(r));
}

}  // namespace
}  // namespace calvaria
