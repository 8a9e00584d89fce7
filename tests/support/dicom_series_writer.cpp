#include "dicom_series_writer.hpp"

#include <gdcmAttribute.h>
#include <gdcmImage.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmTrace.h>
#include <gdcmUIDGenerator.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <stdexcept>

namespace calvaria::test {
namespace {

namespace fs = std::filesystem;

void setString(gdcm::DataSet& dataSet, const gdcm::Tag& tag, const gdcm::VR& vr, const std::string& text) {
  gdcm::DataElement element(tag);
  element.SetVR(vr);
  std::string value = text;
  if (value.size() % 2) value += vr == gdcm::VR::UI ? '\0' : ' ';  // DICOM values have an even length
  element.SetByteValue(value.data(), static_cast<std::uint32_t>(value.size()));
  dataSet.Replace(element);
}

}  // namespace

std::vector<fs::path> writeDicomSeries(const Volume& volume, const fs::path& folder, const DicomWriteOptions& options) {
  fs::create_directories(folder);
  gdcm::Trace::WarningOff();
  gdcm::UIDGenerator uids;
  const std::string seriesUid = options.seriesUid.empty() ? uids.Generate() : options.seriesUid;
  const std::string studyUid = uids.Generate();
  const int nx = volume.size[0], ny = volume.size[1], nz = volume.size[2];
  const Eigen::Vector3d row = volume.direction.col(0), column = volume.direction.col(1);

  std::vector<int> numbers(nz);
  std::iota(numbers.begin(), numbers.end(), 1);
  if (options.topSliceFirst) std::reverse(numbers.begin(), numbers.end());
  std::mt19937 random(7);
  std::vector<int> names(nz);
  for (int k = 0; k < nz; ++k) names[k] = options.shuffledNames ? static_cast<int>(random() % 900000 + 100000) : numbers[k];

  std::vector<fs::path> files;
  std::vector<std::int16_t> pixels;
  for (int k = 0; k < nz; ++k) {
    if (options.skipSlice && *options.skipSlice == k) continue;
    const bool narrow = options.resizeSlice && *options.resizeSlice == k;
    const int width = narrow ? nx / 2 : nx;
    pixels.assign(static_cast<std::size_t>(width) * ny, 0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < width; ++i)
        pixels[static_cast<std::size_t>(j) * width + i] =
            static_cast<std::int16_t>(std::lround(volume.value(i, j, k) - options.rescaleIntercept));

    gdcm::ImageWriter writer;
    gdcm::Image& image = writer.GetImage();
    image.SetNumberOfDimensions(2);
    image.SetDimension(0, static_cast<unsigned>(width));
    image.SetDimension(1, static_cast<unsigned>(ny));
    image.SetPixelFormat(gdcm::PixelFormat::INT16);
    image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    image.SetTransferSyntax(options.implicitVr ? gdcm::TransferSyntax::ImplicitVRLittleEndian : gdcm::TransferSyntax::ExplicitVRLittleEndian);
    Eigen::Vector3d position = volume.position(Eigen::Vector3d(0, 0, k));
    if (options.skewSlice && *options.skewSlice == k) position += 0.2 * volume.spacing.z() * volume.direction.col(2);
    position += std::tan(options.gantryTiltDegrees * M_PI / 180.0) * k * volume.spacing.z() * column;
    const double origin[3] = {position.x(), position.y(), position.z()};
    const double cosines[6] = {row.x(), row.y(), row.z(), column.x(), column.y(), column.z()};
    image.SetOrigin(origin);
    image.SetOrigin(2, origin[2]);  // a 2D image keeps only x and y of the array
    image.SetDirectionCosines(cosines);
    image.SetSpacing(0, volume.spacing.x());
    image.SetSpacing(1, volume.spacing.y());
    image.SetSpacing(2, volume.spacing.z());
    image.SetIntercept(options.rescaleIntercept);
    image.SetSlope(1.0);
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), static_cast<std::uint32_t>(pixels.size() * 2));
    image.SetDataElement(pixelData);

    gdcm::DataSet& dataSet = writer.GetFile().GetDataSet();
    const char* ctStorage = gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage);
    setString(dataSet, gdcm::Tag(0x0008, 0x0016), gdcm::VR::UI, ctStorage);
    setString(dataSet, gdcm::Tag(0x0008, 0x0018), gdcm::VR::UI, uids.Generate());
    setString(dataSet, gdcm::Tag(0x0020, 0x000d), gdcm::VR::UI, studyUid);
    setString(dataSet, gdcm::Tag(0x0020, 0x000e), gdcm::VR::UI, seriesUid);
    setString(dataSet, gdcm::Tag(0x0008, 0x0060), gdcm::VR::CS, options.modality);
    setString(dataSet, gdcm::Tag(0x0008, 0x103e), gdcm::VR::LO, options.description);
    setString(dataSet, gdcm::Tag(0x0020, 0x0011), gdcm::VR::IS, "2");
    setString(dataSet, gdcm::Tag(0x0020, 0x0013), gdcm::VR::IS, std::to_string(numbers[k]));
    setString(dataSet, gdcm::Tag(0x0010, 0x0010), gdcm::VR::PN, "Phantom^Head");
    setString(dataSet, gdcm::Tag(0x0010, 0x0020), gdcm::VR::LO, "PHANTOM-1");  // a DICOMDIR needs the patient and study ids
    setString(dataSet, gdcm::Tag(0x0020, 0x0010), gdcm::VR::SH, "1");
    setString(dataSet, gdcm::Tag(0x0008, 0x0020), gdcm::VR::DA, "20261213");
    setString(dataSet, gdcm::Tag(0x0008, 0x0030), gdcm::VR::TM, "120000");
    if (options.gantryTiltDegrees != 0.0)
      setString(dataSet, gdcm::Tag(0x0018, 0x1120), gdcm::VR::DS, std::to_string(options.gantryTiltDegrees));

    if (options.jpegLossless) {
      gdcm::ImageChangeTransferSyntax change;
      change.SetTransferSyntax(gdcm::TransferSyntax::JPEGLosslessProcess14_1);
      change.SetInput(image);
      if (!change.Change()) throw std::runtime_error("GDCM cannot compress a slice to JPEG lossless");
      writer.SetImage(change.GetOutput());
    }
    char name[32];
    std::snprintf(name, sizeof name, "%s%06d", options.prefix.c_str(), names[k]);
    const fs::path file = folder / name;
    writer.SetFileName(file.string().c_str());
    if (!writer.Write()) throw std::runtime_error("GDCM cannot write " + file.string());
    files.push_back(file);
  }
  return files;
}

Volume resampled(const Volume& volume, const std::array<int, 3>& size) {
  Volume out = volume;
  out.size = size;
  out.type = ScalarType::Float32;
  for (int a = 0; a < 3; ++a) out.spacing[a] = volume.spacing[a] * (volume.size[a] - 1) / std::max(1, size[a] - 1);
  out.data.resize(out.voxelCount() * 4);
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i) {
        const Eigen::Vector3d p(i * out.spacing.x() / volume.spacing.x(), j * out.spacing.y() / volume.spacing.y(),
                                k * out.spacing.z() / volume.spacing.z());
        int c[3];
        double f[3];
        for (int a = 0; a < 3; ++a) {
          c[a] = std::clamp(static_cast<int>(std::floor(p[a])), 0, std::max(0, volume.size[a] - 2));
          f[a] = std::clamp(p[a] - c[a], 0.0, 1.0);
          if (volume.size[a] == 1) c[a] = 0, f[a] = 0.0;
        }
        double value = 0.0;
        for (int corner = 0; corner < 8; ++corner) {
          const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
          const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
          if (w > 0.0) value += w * volume.value(c[0] + di, c[1] + dj, c[2] + dk);
        }
        const auto x = static_cast<float>(value);
        std::memcpy(out.data.data() + 4 * out.index(i, j, k), &x, 4);
      }
  return out;
}

}  // namespace calvaria::test
