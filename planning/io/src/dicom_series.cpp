// DICOM series through GDCM: gdcm::Scanner reads the few header fields of every file that group and
// order the slices (it stops before the pixel data), gdcm::ImageReader decodes one slice at a time
// straight into the volume, so memory stays at the volume's own size.

#include <Eigen/Geometry>
#include <gdcmDirectory.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmScanner.h>
#include <gdcmTag.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/dicom_series.hpp"
#include "calvaria/planning/io/file_io.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

const gdcm::Tag kSeriesUid(0x0020, 0x000e), kModality(0x0008, 0x0060), kSeriesDescription(0x0008, 0x103e),
    kSeriesNumber(0x0020, 0x0011), kPosition(0x0020, 0x0032), kOrientation(0x0020, 0x0037), kRows(0x0028, 0x0010),
    kColumns(0x0028, 0x0011), kPixelSpacing(0x0028, 0x0030), kIntercept(0x0028, 0x1052), kSlope(0x0028, 0x1053),
    kFrames(0x0028, 0x0008), kGantryTilt(0x0018, 0x1120), kBitsStored(0x0028, 0x0101), kSopClass(0x0008, 0x0016);

std::string trimmed(const char* text) {
  if (!text) return {};
  std::string s(text);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  std::size_t a = 0;
  while (a < s.size() && s[a] == ' ') ++a;
  return s.substr(a);
}

// A multi-valued decimal string ("0.5\0.5") as numbers; nullopt when absent or malformed.
std::optional<std::vector<double>> decimals(const std::string& text, std::size_t count) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    std::size_t end = text.find('\\', start);
    if (end == std::string::npos) end = text.size();
    std::string token = text.substr(start, end - start);
    while (!token.empty() && token.back() == ' ') token.pop_back();
    std::size_t a = 0;
    while (a < token.size() && (token[a] == ' ' || token[a] == '+')) ++a;
    double x = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data() + a, token.data() + token.size(), x);
    if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(x)) return std::nullopt;
    values.push_back(x);
    start = end + 1;
  }
  if (values.size() != count) return std::nullopt;
  return values;
}

std::string millimetres(double x) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << x;
  return out.str();
}

// What a reader needs of one slice, from its header.
struct SliceHeader {
  fs::path file;
  Eigen::Vector3d position;
  Eigen::Vector3d row, column;  // ImageOrientationPatient: the directions of increasing column, row index
  Eigen::Vector2d pixelSpacing;  // between columns, between rows
  int rows = 0, columns = 0;
  double slope = 1.0, intercept = 0.0;
  int bitsStored = 16;
};

gdcm::Scanner scanFiles(const gdcm::Directory::FilenamesType& files) {
  gdcm::Trace::WarningOff();  // GDCM's notes on odd files go to stderr; ours name the file and the problem
  gdcm::Scanner scanner;
  for (const gdcm::Tag& tag : {kSeriesUid, kModality, kSeriesDescription, kSeriesNumber, kPosition, kOrientation, kRows,
                               kColumns, kPixelSpacing, kIntercept, kSlope, kFrames, kGantryTilt, kBitsStored, kSopClass})
    scanner.AddTag(tag);
  scanner.Scan(files);
  return scanner;
}

std::string value(const gdcm::Scanner& scanner, const std::string& file, const gdcm::Tag& tag) {
  return trimmed(scanner.GetValue(file.c_str(), tag));
}

std::string seriesName(const DicomSeries& series) {
  std::string name = "series " + series.uid;
  if (!series.description.empty()) name += " (" + series.description + ")";
  return name;
}

// The slice's header, or a FileError naming the series and the field that is missing.
SliceHeader sliceHeader(const gdcm::Scanner& scanner, const fs::path& file, const DicomSeries& series) {
  const std::string name = file.string();
  const auto fail = [&](const std::string& problem) -> FileError {
    return FileError(file, "in " + seriesName(series) + ": " + problem);
  };
  SliceHeader slice;
  slice.file = file;
  const auto position = decimals(value(scanner, name, kPosition), 3);
  const auto orientation = decimals(value(scanner, name, kOrientation), 6);
  const auto spacing = decimals(value(scanner, name, kPixelSpacing), 2);
  if (!position) throw fail("no valid ImagePositionPatient (0020,0032): not a slice of a volume");
  if (!orientation) throw fail("no valid ImageOrientationPatient (0020,0037): not a slice of a volume");
  if (!spacing || (*spacing)[0] <= 0.0 || (*spacing)[1] <= 0.0) throw fail("no valid PixelSpacing (0028,0030)");
  if (const auto frames = decimals(value(scanner, name, kFrames), 1); frames && (*frames)[0] > 1.0)
    throw fail("a multi-frame image (" + value(scanner, name, kFrames) + " frames): enhanced CT is not read");
  slice.position = Eigen::Vector3d((*position)[0], (*position)[1], (*position)[2]);
  slice.row = Eigen::Vector3d((*orientation)[0], (*orientation)[1], (*orientation)[2]);
  slice.column = Eigen::Vector3d((*orientation)[3], (*orientation)[4], (*orientation)[5]);
  if (std::abs(slice.row.norm() - 1.0) > 1e-3 || std::abs(slice.column.norm() - 1.0) > 1e-3 ||
      std::abs(slice.row.dot(slice.column)) > 1e-3)
    throw fail("ImageOrientationPatient is not two perpendicular unit vectors");
  slice.row.normalize();
  slice.column = (slice.column - slice.column.dot(slice.row) * slice.row).normalized();
  slice.pixelSpacing = Eigen::Vector2d((*spacing)[1], (*spacing)[0]);  // DICOM gives the row spacing first
  const auto rows = decimals(value(scanner, name, kRows), 1);
  const auto columns = decimals(value(scanner, name, kColumns), 1);
  if (!rows || !columns || (*rows)[0] < 1 || (*columns)[0] < 1) throw fail("no image size (Rows, Columns)");
  slice.rows = static_cast<int>((*rows)[0]);
  slice.columns = static_cast<int>((*columns)[0]);
  if (const auto slope = decimals(value(scanner, name, kSlope), 1)) slice.slope = (*slope)[0];
  if (const auto intercept = decimals(value(scanner, name, kIntercept), 1)) slice.intercept = (*intercept)[0];
  if (slice.slope == 0.0) throw fail("RescaleSlope is 0");
  if (const auto bits = decimals(value(scanner, name, kBitsStored), 1)) slice.bitsStored = static_cast<int>((*bits)[0]);
  return slice;
}

// The slices sorted along their normal, checked to form one regular grid; returns the volume's geometry.
Volume volumeGeometry(std::vector<SliceHeader>& slices, const DicomSeries& series, const gdcm::Scanner& scanner) {
  const fs::path where = series.files.front().parent_path();
  const auto fail = [&](const std::string& problem) -> FileError { return FileError(where, seriesName(series) + ": " + problem); };
  if (slices.size() < 2) throw fail("has one slice; a volume needs two or more");
  const SliceHeader& first = slices.front();
  for (const SliceHeader& s : slices) {
    if (s.rows != first.rows || s.columns != first.columns)
      throw fail("slices of different sizes (" + std::to_string(first.columns) + " x " + std::to_string(first.rows) + " in " +
                 first.file.filename().string() + ", " + std::to_string(s.columns) + " x " + std::to_string(s.rows) + " in " +
                 s.file.filename().string() + ")");
    if ((s.row - first.row).norm() > 1e-4 || (s.column - first.column).norm() > 1e-4)
      throw fail("slices of different orientations (" + first.file.filename().string() + " and " + s.file.filename().string() + ")");
    if ((s.pixelSpacing - first.pixelSpacing).norm() > 1e-4 * first.pixelSpacing.norm())
      throw fail("slices of different pixel spacings (" + first.file.filename().string() + " and " + s.file.filename().string() + ")");
  }
  const Eigen::Vector3d normal = first.row.cross(first.column);
  std::sort(slices.begin(), slices.end(),
            [&](const SliceHeader& a, const SliceHeader& b) { return a.position.dot(normal) < b.position.dot(normal); });

  std::vector<double> gaps;
  for (std::size_t k = 1; k < slices.size(); ++k) gaps.push_back((slices[k].position - slices[k - 1].position).dot(normal));
  std::vector<double> sorted = gaps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double typical = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    const std::string between = slices[k].file.filename().string() + " and " + slices[k + 1].file.filename().string();
    if (gaps[k] < 0.01 * typical)
      throw fail("two slices at one position (" + between + ", " + millimetres(slices[k].position.dot(normal)) +
                 " mm): more than one acquisition in the series");
    if (gaps[k] > 1.5 * typical) {
      const long missing = std::lround(gaps[k] / typical) - 1;
      throw fail(std::to_string(std::max(1L, missing)) + (missing > 1 ? " slices" : " slice") + " missing between " +
                 millimetres(slices[k].position.dot(normal)) + " and " + millimetres(slices[k + 1].position.dot(normal)) +
                 " mm (" + between + ": a gap of " + millimetres(gaps[k]) + " mm where the slices are " + millimetres(typical) +
                 " mm apart)");
    }
    if (std::abs(gaps[k] - typical) > 0.01 * typical)
      throw fail("uneven slice spacing: " + millimetres(gaps[k]) + " mm between " + between + ", " + millimetres(typical) +
                 " mm elsewhere (more than 1 % off)");
  }

  // Slices whose positions drift sideways were taken with the gantry tilted: the grid is sheared.
  const Eigen::Vector3d run = slices.back().position - slices.front().position;
  const Eigen::Vector3d sideways = run - run.dot(normal) * normal;
  if (sideways.norm() > 0.1 * first.pixelSpacing.minCoeff()) {
    const double degrees = std::atan2(sideways.norm(), run.dot(normal)) * 180.0 / M_PI;
    std::string tilt = value(scanner, first.file.string(), kGantryTilt);
    throw fail("the slices are sheared by a gantry tilt of " + millimetres(degrees) + "°" +
               (tilt.empty() ? std::string() : " (GantryDetectorTilt " + tilt + ")") +
               ": not read; resample the series onto an orthogonal grid first");
  }

  Volume volume;
  volume.size = {first.columns, first.rows, static_cast<int>(slices.size())};
  volume.spacing = Eigen::Vector3d(first.pixelSpacing.x(), first.pixelSpacing.y(), run.dot(normal) / double(slices.size() - 1));
  volume.direction.col(0) = first.row;
  volume.direction.col(1) = first.column;
  volume.direction.col(2) = normal;
  volume.origin = slices.front().position;
  return volume;
}

// Stored pixel values as integers: bits above BitsStored are masked off (unsigned) or sign-extended.
template <typename T>
std::int64_t storedValue(const char* buffer, std::size_t index, int bitsStored) {
  T raw;
  std::memcpy(&raw, buffer + index * sizeof(T), sizeof(T));
  std::int64_t v = raw;
  const int bits = static_cast<int>(8 * sizeof(T));
  if (bitsStored > 0 && bitsStored < bits) {
    const std::int64_t mask = (std::int64_t(1) << bitsStored) - 1;
    v &= mask;
    if (std::is_signed_v<T> && (v >> (bitsStored - 1)) & 1) v -= (std::int64_t(1) << bitsStored);
  }
  return v;
}

// The rescaled (real-world) value of every pixel of one decoded slice.
void rescaledSlice(const gdcm::Image& image, const std::vector<char>& buffer, const SliceHeader& slice,
                   std::vector<double>& out) {
  const std::size_t count = out.size();
  const auto fill = [&](auto reader) {
    for (std::size_t p = 0; p < count; ++p) out[p] = reader(p) * slice.slope + slice.intercept;
  };
  const char* data = buffer.data();
  switch (image.GetPixelFormat().GetScalarType()) {
    case gdcm::PixelFormat::UINT8: fill([&](std::size_t p) { return double(storedValue<std::uint8_t>(data, p, slice.bitsStored)); }); break;
    case gdcm::PixelFormat::INT8: fill([&](std::size_t p) { return double(storedValue<std::int8_t>(data, p, slice.bitsStored)); }); break;
    case gdcm::PixelFormat::UINT12:
    case gdcm::PixelFormat::UINT16: fill([&](std::size_t p) { return double(storedValue<std::uint16_t>(data, p, slice.bitsStored)); }); break;
    case gdcm::PixelFormat::INT12:
    case gdcm::PixelFormat::INT16: fill([&](std::size_t p) { return double(storedValue<std::int16_t>(data, p, slice.bitsStored)); }); break;
    case gdcm::PixelFormat::UINT32: fill([&](std::size_t p) { return double(storedValue<std::uint32_t>(data, p, slice.bitsStored)); }); break;
    case gdcm::PixelFormat::INT32: fill([&](std::size_t p) { return double(storedValue<std::int32_t>(data, p, slice.bitsStored)); }); break;
    case gdcm::PixelFormat::FLOAT32:
      fill([&](std::size_t p) { float f; std::memcpy(&f, data + 4 * p, 4); return double(f); });
      break;
    case gdcm::PixelFormat::FLOAT64:
      fill([&](std::size_t p) { double f; std::memcpy(&f, data + 8 * p, 8); return f; });
      break;
    default:
      throw FileError(slice.file, std::string("pixel type ") + image.GetPixelFormat().GetScalarTypeAsString() + " is not read");
  }
}

// Int16 holds the values when every rescale is by whole numbers (and, checked while reading, the values fit).
bool wholeNumberRescale(const std::vector<SliceHeader>& slices) {
  for (const SliceHeader& s : slices)
    if (s.slope != 1.0 || s.intercept != std::round(s.intercept) || s.bitsStored > 16) return false;
  return true;
}

// The slices read so far, from int16 to float32: a value beyond int16's range came up.
void widenToFloat(Volume& volume) {
  const std::size_t count = volume.voxelCount();
  std::vector<std::byte> wide(count * 4);
  for (std::size_t v = 0; v < count; ++v) {
    std::int16_t x;
    std::memcpy(&x, volume.data.data() + 2 * v, 2);
    const auto f = static_cast<float>(x);
    std::memcpy(wide.data() + 4 * v, &f, 4);
  }
  volume.data = std::move(wide);
  volume.type = ScalarType::Float32;
}

bool hasDicomPreamble(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.seekg(128);
  return in.read(magic, 4) && std::memcmp(magic, "DICM", 4) == 0;
}

bool hasDicomName(const fs::path& path) {
  const std::string e = lowerCaseExtension(path);
  return e == ".dcm" || e == ".ima" || e == ".dicom" || path.filename() == "DICOMDIR";
}

}  // namespace

bool isDicomPath(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return true;
  return hasDicomName(path) || (fs::is_regular_file(path, ec) && lowerCaseExtension(path).empty() && hasDicomPreamble(path));
}

DicomFolder scanDicomFolder(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError(path, "cannot open: no such file or folder");
  DicomFolder folder;
  folder.root = fs::is_directory(path, ec) ? path : path.parent_path().empty() ? fs::path(".") : path.parent_path();
  gdcm::Directory directory;
  directory.Load(folder.root.string(), /*recursive=*/true);
  gdcm::Directory::FilenamesType files;
  for (const std::string& f : directory.GetFilenames())
    if (fs::path(f).filename() != "DICOMDIR") files.push_back(f);
  const gdcm::Scanner scanner = scanFiles(files);

  std::map<std::string, DicomSeries> byUid;
  for (const std::string& f : files) {
    if (!scanner.IsKey(f.c_str())) {
      // A file named as DICOM, or starting like one, that GDCM cannot parse is damaged, not foreign.
      if (hasDicomName(f) || hasDicomPreamble(f)) throw FileError(f, "not a readable DICOM file (damaged or truncated)");
      ++folder.otherFiles;
      continue;
    }
    const std::string uid = value(scanner, f, kSeriesUid);
    DicomSeries& series = byUid[uid];
    if (series.files.empty()) {
      series.uid = uid;
      series.modality = value(scanner, f, kModality);
      series.description = value(scanner, f, kSeriesDescription);
      series.number = value(scanner, f, kSeriesNumber);
      if (const auto rows = decimals(value(scanner, f, kRows), 1)) series.rows = static_cast<int>((*rows)[0]);
      if (const auto columns = decimals(value(scanner, f, kColumns), 1)) series.columns = static_cast<int>((*columns)[0]);
    }
    series.files.emplace_back(f);
  }
  for (auto& [uid, series] : byUid) folder.series.push_back(std::move(series));
  std::stable_sort(folder.series.begin(), folder.series.end(),
                   [](const DicomSeries& a, const DicomSeries& b) { return a.files.size() > b.files.size(); });
  if (folder.series.empty())
    throw FileError(path, "no DICOM files found (" + std::to_string(folder.otherFiles) + " other files)");
  return folder;
}

const DicomSeries& defaultDicomSeries(const DicomFolder& folder, const fs::path& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec) && path.filename() != "DICOMDIR") {
    const fs::path given = fs::weakly_canonical(path, ec);
    for (const DicomSeries& s : folder.series)
      for (const fs::path& f : s.files)
        if (fs::weakly_canonical(f, ec) == given) return s;
  }
  for (const DicomSeries& s : folder.series)
    if (s.modality == "CT") return s;
  return folder.series.front();
}

Volume readDicomSeries(const fs::path& path, const std::string& seriesUid) {
  const DicomFolder folder = scanDicomFolder(path);
  if (seriesUid.empty()) return readDicomSeries(defaultDicomSeries(folder, path));
  for (const DicomSeries& s : folder.series)
    if (s.uid == seriesUid) return readDicomSeries(s);
  std::string known;
  for (const DicomSeries& s : folder.series) known += (known.empty() ? "" : ", ") + s.uid;
  throw FileError(path, "no series " + seriesUid + " here (it has " + known + ")");
}

Volume readDicomSeries(const DicomSeries& series) {
  gdcm::Directory::FilenamesType files;
  for (const fs::path& f : series.files) files.push_back(f.string());
  const gdcm::Scanner scanner = scanFiles(files);
  std::vector<SliceHeader> slices;
  for (const fs::path& f : series.files) {
    if (value(scanner, f.string(), kRows).empty())
      throw FileError(f, "in " + seriesName(series) + ": holds no image");
    slices.push_back(sliceHeader(scanner, f, series));
  }
  Volume volume = volumeGeometry(slices, series, scanner);
  volume.units = series.modality == "CT" ? VoxelUnits::Hounsfield : VoxelUnits::Unknown;
  volume.type = wholeNumberRescale(slices) ? ScalarType::Int16 : ScalarType::Float32;
  const std::size_t perSlice = static_cast<std::size_t>(volume.size[0]) * static_cast<std::size_t>(volume.size[1]);
  volume.data.resize(volume.voxelCount() * bytesPerVoxel(volume.type));

  std::vector<char> buffer;
  std::vector<double> values(perSlice);
  for (std::size_t k = 0; k < slices.size(); ++k) {
    const SliceHeader& slice = slices[k];
    gdcm::ImageReader reader;
    reader.SetFileName(slice.file.string().c_str());
    if (!reader.Read()) throw FileError(slice.file, "in " + seriesName(series) + ": the image cannot be read (damaged, or not an image)");
    const gdcm::Image& image = reader.GetImage();
    if (image.GetPixelFormat().GetSamplesPerPixel() != 1)
      throw FileError(slice.file, "in " + seriesName(series) + ": a colour image, not a CT or MR slice");
    if (image.GetColumns() != static_cast<unsigned>(slice.columns) || image.GetRows() != static_cast<unsigned>(slice.rows))
      throw FileError(slice.file, "in " + seriesName(series) + ": the pixel data does not match Rows and Columns");
    buffer.resize(image.GetBufferLength());
    if (!image.GetBuffer(buffer.data()) || buffer.size() < perSlice * image.GetPixelFormat().GetPixelSize())
      throw FileError(slice.file, "in " + seriesName(series) + ": the pixel data cannot be decoded (truncated?)");
    rescaledSlice(image, buffer, slice, values);
    if (volume.type == ScalarType::Int16 &&
        std::any_of(values.begin(), values.end(), [](double v) { return v < -32768.0 || v > 32767.0; }))
      widenToFloat(volume);
    std::byte* target = volume.data.data() + k * perSlice * bytesPerVoxel(volume.type);
    if (volume.type == ScalarType::Int16) {
      for (std::size_t p = 0; p < perSlice; ++p) {
        const auto v = static_cast<std::int16_t>(values[p]);
        std::memcpy(target + 2 * p, &v, 2);
      }
    } else {
      for (std::size_t p = 0; p < perSlice; ++p) {
        const auto v = static_cast<float>(values[p]);
        std::memcpy(target + 4 * p, &v, 4);
      }
    }
  }
  validateVolume(volume, series.files.front().parent_path().string());
  return volume;
}

}  // namespace calvaria
