// NRRD and MetaImage reading, and MetaImage writing: geometry (sizes, spacing, origin, LPS directions) and voxel values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/volume_io.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;
const fs::path kGood = fs::path(CALVARIA_TEST_DATA) / "good";

void expectCorpusMask(const Volume& v, const std::string& name) {
  // 4 x 3 x 2 voxels holding 0..23 in storage order, spacing 1 x 1 x 2 mm.
  EXPECT_EQ(v.size, (std::array<int, 3>{4, 3, 2})) << name;
  EXPECT_EQ(v.type, ScalarType::UInt8) << name;
  EXPECT_EQ(v.spacing, Eigen::Vector3d(1, 1, 2)) << name;
  EXPECT_EQ(v.value(3, 2, 1), 23.0) << name;
  EXPECT_EQ(v.value(1, 0, 1), 13.0) << name;
}

TEST(VolumeIo, NrrdRawGzipAndMetaImageAgree) {
  for (const char* name : {"mask_raw.nrrd", "mask_gzip.nrrd", "mask.mhd"}) {
    const Volume v = readVolume(kGood / name);
    expectCorpusMask(v, name);
    EXPECT_EQ(v.origin, Eigen::Vector3d::Zero()) << name;
    EXPECT_TRUE(v.direction.isIdentity()) << name;
  }
}

TEST(VolumeIo, RasNrrdIsTurnedIntoLps) {
  // RAS origin (10, 20, 30) is LPS (-10, -20, 30); the i and j axes now run towards -x and -y.
  const Volume v = readVolume(kGood / "mask_ras.nrrd");
  expectCorpusMask(v, "mask_ras.nrrd");
  EXPECT_EQ(v.origin, Eigen::Vector3d(-10, -20, 30));
  EXPECT_EQ(v.position(Eigen::Vector3d(1, 1, 1)), Eigen::Vector3d(-11, -21, 32));
}

TEST(VolumeIo, BundledSkullMaskHasItsDocumentedGeometry) {
  // assets/volumes/SOURCE.md: 160 x 232 x 160 uint8, spacing 1.0 x 0.898 x 0.898 mm, LPS origin.
  const Volume v = readVolume(fs::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd");
  EXPECT_EQ(v.size, (std::array<int, 3>{160, 232, 160}));
  EXPECT_EQ(v.type, ScalarType::UInt8);
  EXPECT_NEAR(v.spacing.y(), 0.898437, 1e-6);
  EXPECT_NEAR(v.origin.x(), 229.26, 1e-9);
  EXPECT_NEAR(v.origin.y(), -126.419, 1e-9);
}

TEST(VolumeIo, BundledHeadCtKeepsItsSignedVoxels) {
  const Volume v = readVolume(fs::path(CALVARIA_ASSETS) / "ct" / "headsq.mhd");
  EXPECT_EQ(v.size, (std::array<int, 3>{64, 64, 93}));
  EXPECT_EQ(v.type, ScalarType::Int16);
  EXPECT_EQ(v.spacing, Eigen::Vector3d(3.2, 3.2, 1.5));
  double highest = 0.0;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) highest = std::max(highest, v.value(i));
  EXPECT_GT(highest, 1150.0);  // bone is present (values are about HU + 1024)
}

TEST(VolumeIo, WrittenMetaImageReadsBackTheSame) {
  // The signed CT, its spacing and origin, with a direction that is not the identity.
  Volume v = readVolume(fs::path(CALVARIA_ASSETS) / "ct" / "headsq.mhd");
  v.direction << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  v.origin = Eigen::Vector3d(-12.5, 3.25, 100.0);
  const fs::path path = fs::temp_directory_path() / ("calvaria_volume_io_" + std::to_string(::getpid()) + ".mha");
  writeMetaImage(path, v);
  const Volume back = readVolume(path);
  fs::remove(path);
  EXPECT_EQ(back.size, v.size);
  EXPECT_EQ(back.type, v.type);
  EXPECT_EQ(back.spacing, v.spacing);
  EXPECT_EQ(back.origin, v.origin);
  EXPECT_EQ(back.direction, v.direction);
  EXPECT_EQ(back.data, v.data);
  EXPECT_THROW(writeMetaImage(fs::temp_directory_path() / "volume.mhd", v), FileError);  // only .mha
}

TEST(VolumeIo, UnknownExtensionIsRefused) { EXPECT_THROW(readVolume("head.dcm"), FileError); }

}  // namespace
}  // namespace calvaria
