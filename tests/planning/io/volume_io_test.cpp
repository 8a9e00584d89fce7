// NRRD, NIfTI, Slicer segmentation and MetaImage reading and writing: geometry (sizes, spacing, origin, LPS directions) and voxel values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nifti1.h>

#include <Eigen/Geometry>

#include <cstring>
#include <filesystem>
#include <fstream>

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
  EXPECT_THROW(writeMetaImage(fs::temp_directory_path() / "volume.mhdx", v), FileError);
}

TEST(VolumeIo, UnknownExtensionIsRefused) {
  EXPECT_THROW(readVolume("head.vti"), FileError);
  EXPECT_THROW(writeVolume(fs::temp_directory_path() / "head.vti", Volume{}), FileError);
}

// The head CT with a direction that is not the identity, an origin off zero and HU values.
Volume obliqueHeadCt() {
  Volume v = readVolume(fs::path(CALVARIA_ASSETS) / "ct" / "headsq.mhd");
  v.direction = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0.5).normalized()).toRotationMatrix();
  v.origin = Eigen::Vector3d(-12.5, 3.25, 100.0);
  return convertedTo(v, ScalarType::Int16);
}

TEST(VolumeIo, EveryWrittenFormatReadsBackTheSame) {
  const Volume v = obliqueHeadCt();
  const fs::path folder = fs::temp_directory_path() / ("calvaria_volume_formats_" + std::to_string(::getpid()));
  for (const char* name : {"ct.nrrd", "ct.nii", "ct.nii.gz", "ct.mha", "ct.mhd"}) {
    writeVolume(folder / name, v);
    const Volume back = readVolume(folder / name);
    EXPECT_EQ(back.size, v.size) << name;
    EXPECT_EQ(back.type, v.type) << name;
    EXPECT_TRUE(back.spacing.isApprox(v.spacing, 1e-6)) << name;
    EXPECT_LT((back.origin - v.origin).norm(), 1e-4) << name;  // NIfTI's header holds floats
    EXPECT_TRUE(back.direction.isApprox(v.direction, 1e-5)) << name << "\n" << back.direction;
    EXPECT_EQ(back.data, v.data) << name;
  }
  EXPECT_TRUE(fs::exists(folder / "ct.raw"));  // the .mhd's voxels
  fs::remove_all(folder);
}

// A NIfTI-1 file made byte by byte, as another program writes it: an sform in RAS, or a qform only.
fs::path handMadeNifti(const fs::path& path, bool sform) {
  nifti_1_header h{};
  h.sizeof_hdr = 348;
  h.dim[0] = 3, h.dim[1] = 4, h.dim[2] = 3, h.dim[3] = 2;
  for (int d = 4; d < 8; ++d) h.dim[d] = 1;
  h.datatype = DT_INT16, h.bitpix = 16;
  h.pixdim[0] = 1, h.pixdim[1] = 2, h.pixdim[2] = 3, h.pixdim[3] = 4;
  h.vox_offset = 352;
  h.xyzt_units = NIFTI_UNITS_MM;
  if (sform) {
    // i runs toward the patient's right (RAS +x), j anterior, k superior; voxel 0 at RAS (-50, 20, 30).
    h.sform_code = NIFTI_XFORM_SCANNER_ANAT;
    const float x[4] = {2, 0, 0, -50}, y[4] = {0, 3, 0, 20}, z[4] = {0, 0, 4, 30};
    std::memcpy(h.srow_x, x, sizeof x), std::memcpy(h.srow_y, y, sizeof y), std::memcpy(h.srow_z, z, sizeof z);
  } else {
    // The identity rotation by quaternion, voxel 0 at RAS (-50, 20, 30).
    h.qform_code = NIFTI_XFORM_SCANNER_ANAT;
    h.qoffset_x = -50, h.qoffset_y = 20, h.qoffset_z = 30;
  }
  std::memcpy(h.magic, "n+1\0", 4);
  std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
  bytes.append(4, '\0');
  for (std::int16_t v = 0; v < 24; ++v) bytes.append(reinterpret_cast<const char*>(&v), 2);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(VolumeIo, NiftiRasIsTurnedIntoLpsFromTheSformOrTheQform) {
  for (const bool sform : {true, false}) {
    const fs::path path = handMadeNifti(fs::temp_directory_path() / ("calvaria_ras_" + std::to_string(::getpid()) + ".nii"), sform);
    const Volume v = readVolume(path);
    fs::remove(path);
    EXPECT_EQ(v.size, (std::array<int, 3>{4, 3, 2}));
    EXPECT_EQ(v.spacing, Eigen::Vector3d(2, 3, 4)) << sform;
    // RAS (-50, 20, 30) is LPS (50, -20, 30); the i axis toward the right is LPS -x.
    EXPECT_LT((v.origin - Eigen::Vector3d(50, -20, 30)).norm(), 1e-5) << sform;
    EXPECT_LT((v.position(Eigen::Vector3d(1, 1, 1)) - Eigen::Vector3d(48, -23, 34)).norm(), 1e-5) << sform;
    EXPECT_EQ(v.value(3, 2, 1), 23.0);
  }
}

TEST(VolumeIo, OurNiftiHoldsRasAsEveryOtherReaderExpects) {
  // The other way: the file written from an LPS volume stores RAS in its sform.
  Volume v = obliqueHeadCt();
  v.direction.setIdentity();
  v.origin = Eigen::Vector3d(10, 20, 30);
  const fs::path path = fs::temp_directory_path() / ("calvaria_lps_" + std::to_string(::getpid()) + ".nii");
  writeNifti(path, v);
  nifti_1_header h{};
  std::ifstream(path, std::ios::binary).read(reinterpret_cast<char*>(&h), sizeof h);
  fs::remove(path);
  EXPECT_EQ(h.sform_code, NIFTI_XFORM_SCANNER_ANAT);
  EXPECT_FLOAT_EQ(h.srow_x[0], -3.2f);  // LPS +x is RAS -x
  EXPECT_FLOAT_EQ(h.srow_x[3], -10.0f);
  EXPECT_FLOAT_EQ(h.srow_y[1], -3.2f);
  EXPECT_FLOAT_EQ(h.srow_y[3], -20.0f);
  EXPECT_FLOAT_EQ(h.srow_z[2], 1.5f);
  EXPECT_FLOAT_EQ(h.srow_z[3], 30.0f);
}

VolumeReadOptions segment(const std::string& name) {
  VolumeReadOptions options;
  options.segment = name;
  return options;
}

VolumeReadOptions label(int value) {
  VolumeReadOptions options;
  options.label = value;
  return options;
}

TEST(VolumeIo, ASlicerSegmentationGivesOneSegmentByNameOrLabel) {
  const fs::path path = fs::temp_directory_path() / ("calvaria_" + std::to_string(::getpid()) + ".seg.nrrd");
  std::string bytes =
      "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: right-anterior-superior\nsizes: 4 3 2\n"
      "space directions: (1,0,0) (0,1,0) (0,0,2)\nkinds: domain domain domain\nencoding: raw\nspace origin: (0,0,0)\n"
      "Segment0_ID:=Segment_1\nSegment0_Name:=Skull\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
      "Segment1_ID:=Segment_2\nSegment1_Name:=Skin\nSegment1_LabelValue:=2\nSegment1_Layer:=0\n\n";
  for (int v = 0; v < 24; ++v) bytes += static_cast<char>(v % 3);  // 8 voxels of each label 0, 1, 2
  std::ofstream(path, std::ios::binary) << bytes;
  const auto segments = segmentationSegments(path);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[1].name, "Skin");
  EXPECT_EQ(segments[1].label, 2);
  const Volume skull = readVolume(path, segment("Skull"));
  const Volume skin = readVolume(path, label(2));
  EXPECT_EQ(skull.type, ScalarType::UInt8);
  EXPECT_EQ(skull.value(1, 0, 0), 1.0);  // voxel 1 is label 1
  EXPECT_EQ(skull.value(2, 0, 0), 0.0);
  EXPECT_EQ(skin.value(2, 0, 0), 1.0);
  EXPECT_EQ(skin.value(1, 0, 0), 0.0);
  EXPECT_EQ(skull.origin, Eigen::Vector3d::Zero());
  EXPECT_EQ(skull.direction.col(0), Eigen::Vector3d(-1, 0, 0));  // RAS turned into LPS
  try {
    readVolume(path);
    ADD_FAILURE() << "a two-segment file was read without a choice";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("2 segments ('Skull' (label 1), 'Skin' (label 2)): choose one with --segment NAME or --label N"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(readVolume(path, segment("Brain")), FileError);
  fs::remove(path);
}

TEST(VolumeIo, ACtIsToldFromAMaskByItsValues) {
  Volume ct = obliqueHeadCt();
  EXPECT_EQ(inferredUnits(ct), VoxelUnits::Unknown);  // the bundled CT is stored as HU + 1024
  for (std::size_t v = 0; v < ct.voxelCount(); ++v) {
    const auto hu = static_cast<std::int16_t>(ct.value(v) - 1024);
    std::memcpy(ct.data.data() + 2 * v, &hu, 2);
  }
  EXPECT_EQ(inferredUnits(ct), VoxelUnits::Hounsfield);
  EXPECT_EQ(inferredUnits(readVolume(fs::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd")), VoxelUnits::Unknown);
}

}  // namespace
}  // namespace calvaria
