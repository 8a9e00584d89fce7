// DICOM series written with GDCM from the bundled head CT and read back: every voxel at its LPS place,
// whatever the slice order, file names, orientation or compression; and every series that is not one
// regular grid refused with what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <Eigen/Geometry>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/dicom_series.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "dicom_series_writer.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

// The bundled CT in HU: its voxels are HU + 1024 (air about 0, bone above 1150).
Volume headCtInHu() {
  Volume ct = readVolume(fs::path(CALVARIA_ASSETS) / "ct" / "headsq.mhd");
  for (std::size_t v = 0; v < ct.voxelCount(); ++v) {
    const auto hu = static_cast<std::int16_t>(ct.value(v) - 1024.0);
    std::memcpy(ct.data.data() + 2 * v, &hu, 2);
  }
  ct.origin = Eigen::Vector3d(-102.4, -120.0, -60.0);
  return ct;
}

class DicomSeriesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("calvaria_dicom_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // The error a read of `path` gives, or "" when it reads.
  static std::string readError(const fs::path& path) {
    try {
      readDicomSeries(path);
    } catch (const FileError& e) {
      return e.what();
    }
    return "";
  }

  fs::path folder_;
};

// Writing options with one change from the defaults.
test::DicomWriteOptions with(const std::function<void(test::DicomWriteOptions&)>& change) {
  test::DicomWriteOptions options;
  change(options);
  return options;
}

VolumeReadOptions series(const std::string& uid) {
  VolumeReadOptions options;
  options.seriesUid = uid;
  return options;
}

void expectSameVoxels(const Volume& read, const Volume& written) {
  ASSERT_EQ(read.size, written.size);
  EXPECT_TRUE(read.spacing.isApprox(written.spacing, 1e-6)) << read.spacing.transpose();
  EXPECT_LT((read.origin - written.origin).norm(), 1e-4) << read.origin.transpose();
  EXPECT_TRUE(read.direction.isApprox(written.direction, 1e-6)) << read.direction;
  std::size_t different = 0;
  for (std::size_t v = 0; v < written.voxelCount(); ++v) different += read.value(v) != written.value(v);
  EXPECT_EQ(different, 0u);
}

TEST_F(DicomSeriesTest, AxialSeriesReadsBackVoxelForVoxelInHounsfieldUnits) {
  const Volume ct = headCtInHu();
  test::writeDicomSeries(ct, folder_);
  const Volume read = readVolume(folder_);
  expectSameVoxels(read, ct);
  EXPECT_EQ(read.type, ScalarType::Int16);
  EXPECT_EQ(read.units, VoxelUnits::Hounsfield);
  EXPECT_EQ(defaultBoneThreshold(read), kBoneThresholdHu);
}

TEST_F(DicomSeriesTest, TopSliceFirstAndShuffledNamesAreOrderedByPosition) {
  const Volume ct = headCtInHu();
  test::writeDicomSeries(ct, folder_ / "top_first", with([](auto& o) {
    o.topSliceFirst = true;
    o.implicitVr = true;  // and in the older transfer syntax
  }));
  test::writeDicomSeries(ct, folder_ / "shuffled", with([](auto& o) { o.shuffledNames = true; }));
  const Volume topFirst = readVolume(folder_ / "top_first");
  const Volume shuffled = readVolume(folder_ / "shuffled");
  expectSameVoxels(topFirst, ct);
  expectSameVoxels(shuffled, ct);
  EXPECT_EQ(sha256OfVolume(topFirst), sha256OfVolume(shuffled));  // a plan's hash follows the content, not the names
}

TEST_F(DicomSeriesTest, ObliqueOrientationIsKeptAsTheDirectionMatrix) {
  Volume ct = headCtInHu();
  ct.direction = (Eigen::AngleAxisd(0.35, Eigen::Vector3d(1, 0.4, 0.2).normalized())).toRotationMatrix();
  test::writeDicomSeries(ct, folder_);
  const Volume read = readVolume(folder_);
  expectSameVoxels(read, ct);
  // The last voxel is where the scanner put it, in LPS.
  const Eigen::Vector3d far(ct.size[0] - 1, ct.size[1] - 1, ct.size[2] - 1);
  EXPECT_LT((read.position(far) - ct.position(far)).norm(), 1e-3);
}

TEST_F(DicomSeriesTest, CompressedSlicesAreDecoded) {
  const Volume ct = headCtInHu();
  test::writeDicomSeries(ct, folder_, with([](auto& o) { o.jpegLossless = true; }));
  expectSameVoxels(readVolume(folder_), ct);
}

TEST_F(DicomSeriesTest, AFolderWithTwoSeriesListsBothAndReadsTheLargerCtUnlessTold) {
  const Volume ct = headCtInHu();
  Volume scout = ct;  // a short second series: every third slice
  scout.size[2] = 20;
  scout.spacing.z() *= 3;
  scout.data.resize(scout.voxelCount() * 2);
  for (int k = 0; k < 20; ++k)
    std::memcpy(scout.data.data() + 2 * scout.index(0, 0, k), ct.data.data() + 2 * ct.index(0, 0, 3 * k),
                2 * static_cast<std::size_t>(ct.size[0] * ct.size[1]));
  test::writeDicomSeries(ct, folder_ / "a", with([](auto& o) {
    o.seriesUid = "1.2.826.0.1.3680043.2.1125.1";
    o.description = "Head 1.5 mm";
  }));
  const auto scoutFiles = test::writeDicomSeries(
      scout, folder_ / "b", with([](auto& o) {
        o.seriesUid = "1.2.826.0.1.3680043.2.1125.2";
        o.description = "Head 4.5 mm";
        o.prefix = "S";
      }));

  const DicomFolder found = scanDicomFolder(folder_);
  ASSERT_EQ(found.series.size(), 2u);
  EXPECT_EQ(found.series[0].uid, "1.2.826.0.1.3680043.2.1125.1");
  EXPECT_EQ(found.series[0].files.size(), 93u);
  EXPECT_EQ(found.series[1].description, "Head 4.5 mm");
  EXPECT_EQ(found.series[1].modality, "CT");
  EXPECT_EQ(found.series[1].columns, 64);

  EXPECT_EQ(readVolume(folder_).size[2], 93);
  EXPECT_EQ(readVolume(folder_, series("1.2.826.0.1.3680043.2.1125.2")).size[2], 20);
  expectSameVoxels(readVolume(scoutFiles[5]), scout);  // one file of a series reads its series
  try {
    readVolume(folder_, series("1.2.3"));
    ADD_FAILURE() << "an unknown series was read";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("no series 1.2.3 here (it has 1.2.826.0.1.3680043.2.1125.1, "), std::string::npos) << e.what();
  }
}

TEST_F(DicomSeriesTest, ASeriesThatIsNotOneRegularGridIsRefusedWithWhatIsWrong) {
  const Volume ct = headCtInHu();
  struct Case {
    const char* name;
    test::DicomWriteOptions options;
    const char* says;
  };
  const std::vector<Case> cases = {
      {"missing", with([](auto& o) { o.skipSlice = 40; }), "1 slice missing between -1.50 and 1.50 mm"},
      {"uneven", with([](auto& o) { o.skewSlice = 40; }), "uneven slice spacing: 1.80 mm between"},
      {"sizes", with([](auto& o) { o.resizeSlice = 12; }), "slices of different sizes (64 x 64 in"},
      {"tilt", with([](auto& o) { o.gantryTiltDegrees = 12.0; }), "sheared by a gantry tilt of 12.00° (GantryDetectorTilt 12"},
  };
  for (const Case& c : cases) {
    test::writeDicomSeries(ct, folder_ / c.name, c.options);
    const std::string error = readError(folder_ / c.name);
    EXPECT_NE(error.find(c.says), std::string::npos) << c.name << ": " << error;
    EXPECT_NE(error.find("series "), std::string::npos) << c.name << " names the series: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << c.name << ": one line";
  }
}

TEST_F(DicomSeriesTest, ADamagedSliceOrAFolderWithoutDicomIsNamed) {
  const Volume ct = headCtInHu();
  const auto files = test::writeDicomSeries(ct, folder_ / "series");
  // A slice cut short by a failed copy, named as archives name slices.
  const std::string bytes = [&] {
    std::ifstream in(files[10], std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::ofstream(folder_ / "series" / "IM000011.dcm", std::ios::binary).write(bytes.data(), 100);
  EXPECT_NE(readError(folder_ / "series").find("IM000011.dcm: not a readable DICOM file"), std::string::npos)
      << readError(folder_ / "series");

  fs::create_directories(folder_ / "empty");
  std::ofstream(folder_ / "empty" / "notes.txt") << "no images here\n";
  EXPECT_NE(readError(folder_ / "empty").find("no DICOM files found (1 other files)"), std::string::npos)
      << readError(folder_ / "empty");
  EXPECT_NE(readError(folder_ / "nowhere").find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace calvaria
