// MetaImage (ITK's .mhd with a separate data file, or .mha with the data after the header).

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <charconv>
#include <cstring>
#include <map>
#include <sstream>
#include <string_view>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"

namespace calvaria {
namespace {

std::string trim(std::string_view text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  return std::string(text.substr(a, b - a));
}

std::vector<double> numbers(const std::string& value, std::size_t count, const std::string& key,
                            const std::filesystem::path& path) {
  std::vector<double> result;
  std::istringstream in(value);
  std::string token;
  while (in >> token) {
    double x = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(x))
      throw FileError(path, key + ": '" + token + "' is not a finite number");
    result.push_back(x);
  }
  if (result.size() != count)
    throw FileError(path, key + ": expected " + std::to_string(count) + " numbers, found " + std::to_string(result.size()));
  return result;
}

// MetaImage's names of the voxel types, for reading and writing.
constexpr std::array<std::pair<std::string_view, ScalarType>, 8> kElementTypes = {{
    {"MET_CHAR", ScalarType::Int8}, {"MET_UCHAR", ScalarType::UInt8}, {"MET_SHORT", ScalarType::Int16},
    {"MET_USHORT", ScalarType::UInt16}, {"MET_INT", ScalarType::Int32}, {"MET_UINT", ScalarType::UInt32},
    {"MET_FLOAT", ScalarType::Float32}, {"MET_DOUBLE", ScalarType::Float64}}};

ScalarType elementType(const std::string& name, const std::filesystem::path& path) {
  for (const auto& [metName, type] : kElementTypes)
    if (metName == name) return type;
  throw FileError(path, "ElementType " + name + " is not supported");
}

std::string_view elementTypeName(ScalarType type) {
  for (const auto& [metName, t] : kElementTypes)
    if (t == type) return metName;
  return "MET_UCHAR";  // unreachable: every ScalarType is in the table
}

bool isTrue(const std::string& value) {
  std::string v = value;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  return v == "true" || v == "1";
}

}  // namespace

Volume readMetaImage(const std::filesystem::path& path) {
  const std::string bytes = readFileBytes(path);
  std::map<std::string, std::string> header;
  std::size_t pos = 0;
  std::size_t dataStart = std::string::npos;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    const std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    const std::size_t equals = line.find('=');
    if (equals == std::string_view::npos) {
      if (trim(line).empty()) continue;
      throw FileError(path, "header line without '=': " + trim(line.substr(0, 60)));
    }
    const std::string key = trim(line.substr(0, equals));
    header[key] = trim(line.substr(equals + 1));
    if (key == "ElementDataFile") {  // always the last header line
      dataStart = std::min(pos, bytes.size());
      break;
    }
  }
  const auto need = [&](const std::string& key) -> const std::string& {
    const auto it = header.find(key);
    if (it == header.end()) throw FileError(path, "the MetaImage header has no " + key);
    return it->second;
  };
  const auto get = [&](std::initializer_list<const char*> keys) -> const std::string* {
    for (const char* key : keys)
      if (auto it = header.find(key); it != header.end()) return &it->second;
    return nullptr;
  };

  if (numbers(need("NDims"), 1, "NDims", path)[0] != 3) throw FileError(path, "expected a 3D image (NDims = 3)");
  if (const auto* channels = get({"ElementNumberOfChannels"}); channels && numbers(*channels, 1, "ElementNumberOfChannels", path)[0] != 1)
    throw FileError(path, "images with several channels per voxel are not supported");

  Volume volume;
  volume.type = elementType(need("ElementType"), path);
  const std::vector<double> dims = numbers(need("DimSize"), 3, "DimSize", path);
  for (int a = 0; a < 3; ++a) {
    if (dims[a] < 1 || dims[a] != std::floor(dims[a]) || dims[a] > 1e5)
      throw FileError(path, "DimSize must be three positive whole numbers");
    volume.size[a] = static_cast<int>(dims[a]);
  }
  if (const auto* spacing = get({"ElementSpacing", "ElementSize"})) {
    const std::vector<double> s = numbers(*spacing, 3, "ElementSpacing", path);
    volume.spacing = Eigen::Vector3d(s[0], s[1], s[2]);
  }
  if (const auto* offset = get({"Offset", "Position", "Origin"})) {
    const std::vector<double> o = numbers(*offset, 3, "Offset", path);
    volume.origin = Eigen::Vector3d(o[0], o[1], o[2]);
  }
  if (const auto* matrix = get({"TransformMatrix", "Rotation", "Orientation"})) {
    const std::vector<double> m = numbers(*matrix, 9, "TransformMatrix", path);
    for (int a = 0; a < 3; ++a) volume.direction.col(a) = Eigen::Vector3d(m[3 * a], m[3 * a + 1], m[3 * a + 2]);
  }
  const std::string* msb = get({"ElementByteOrderMSB", "BinaryDataByteOrderMSB"});
  const bool bigEndian = msb && isTrue(*msb);
  const std::string* compressed = get({"CompressedData"});

  // The voxel bytes: in this file after the header (LOCAL) or in the named file beside it.
  const std::string& dataFile = need("ElementDataFile");
  std::string stored;
  std::filesystem::path dataPath = path;
  if (dataFile == "LOCAL") {
    stored = bytes.substr(dataStart);
  } else {
    if (dataFile.find('%') != std::string::npos || dataFile == "LIST")
      throw FileError(path, "ElementDataFile lists of slices are not supported");
    dataPath = path.parent_path() / dataFile;
    stored = readFileBytes(dataPath);
  }
  const std::size_t expected = volume.voxelCount() * bytesPerVoxel(volume.type);
  if (compressed && isTrue(*compressed)) {
    volume.data.resize(expected);
    uLongf length = static_cast<uLongf>(expected);
    const int status = uncompress(reinterpret_cast<Bytef*>(volume.data.data()), &length,
                                  reinterpret_cast<const Bytef*>(stored.data()), static_cast<uLong>(stored.size()));
    if (status != Z_OK || length != expected)
      throw FileError(dataPath, "compressed voxel data is corrupt or truncated (zlib status " + std::to_string(status) + ")");
  } else {
    // HeaderSize skips leading bytes of the data file; -1 means the voxels are its last bytes.
    double headerSize = 0.0;
    if (const auto* h = get({"HeaderSize"})) headerSize = numbers(*h, 1, "HeaderSize", path)[0];
    const std::size_t skip = headerSize < 0.0 ? (stored.size() > expected ? stored.size() - expected : 0)
                                              : static_cast<std::size_t>(headerSize);
    if (stored.size() < skip + expected)
      throw FileError(dataPath, "truncated: expected " + std::to_string(expected) + " bytes of voxel data, found " +
                                    std::to_string(stored.size() > skip ? stored.size() - skip : 0));
    if (stored.size() > skip + expected)
      throw FileError(dataPath, "holds " + std::to_string(stored.size() - skip) + " bytes of voxel data, but DimSize and "
                                "ElementType give " + std::to_string(expected));
    volume.data.resize(expected);
    std::memcpy(volume.data.data(), stored.data() + skip, expected);
  }
  if (bigEndian && bytesPerVoxel(volume.type) > 1) {
    const std::size_t width = bytesPerVoxel(volume.type);
    for (std::size_t v = 0; v < volume.voxelCount(); ++v)
      std::reverse(volume.data.begin() + static_cast<std::ptrdiff_t>(v * width),
                   volume.data.begin() + static_cast<std::ptrdiff_t>((v + 1) * width));
  }
  validateVolume(volume, path.string());
  return volume;
}

void writeMetaImage(const std::filesystem::path& path, const Volume& volume) {
  const std::string extension = lowerCaseExtension(path);
  if (extension != ".mha" && extension != ".mhd")
    throw FileError(path, "a MetaImage is written as .mha (header and voxels in one file) or .mhd (beside a .raw)");
  validateVolume(volume, path.string());
  std::ostringstream header;
  header.precision(17);
  const Eigen::Matrix3d& d = volume.direction;
  header << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\n"
         << "TransformMatrix = " << d(0, 0) << ' ' << d(1, 0) << ' ' << d(2, 0) << ' ' << d(0, 1) << ' ' << d(1, 1) << ' ' << d(2, 1)
         << ' ' << d(0, 2) << ' ' << d(1, 2) << ' ' << d(2, 2) << "\nOffset = " << volume.origin.x() << ' ' << volume.origin.y() << ' '
         << volume.origin.z() << "\nAnatomicalOrientation = RAI\nElementSpacing = " << volume.spacing.x() << ' ' << volume.spacing.y()
         << ' ' << volume.spacing.z() << "\nDimSize = " << volume.size[0] << ' ' << volume.size[1] << ' ' << volume.size[2]
         << "\nElementType = " << elementTypeName(volume.type) << "\nElementDataFile = ";
  const std::string_view voxels(reinterpret_cast<const char*>(volume.data.data()), volume.data.size());  // little-endian
  if (extension == ".mhd") {
    // The data file first: a header never names voxels that are not there.
    const std::filesystem::path dataFile = std::filesystem::path(path).replace_extension(".raw");
    writeFileAtomically(dataFile, voxels);
    header << dataFile.filename().string() << '\n';
    writeFileAtomically(path, header.str());
    return;
  }
  header << "LOCAL\n";
  std::string bytes = header.str();
  bytes.append(voxels);
  writeFileAtomically(path, bytes);
}

}  // namespace calvaria
