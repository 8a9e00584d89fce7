// NRRD through teem, which handles raw, gzip and detached-header (.nhdr) variants; written by hand
// (a short text header and gzip-compressed voxels) so that the write is atomic.

#include <teem/nrrd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "gzip.hpp"
#include "nrrd_detail.hpp"

namespace calvaria {
namespace detail {
namespace {

// teem reports errors as a stack of "[nrrd] function: message" lines, outermost first; the innermost
// line says what was wrong with the file.
std::string teemError() {
  char* message = biffGetDone(nrrdBiffKey);
  std::string text = message ? message : "";
  std::free(message);
  std::string innermost;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    if (const auto colon = line.find(": "); line.rfind("[", 0) == 0 && colon != std::string::npos) line = line.substr(colon + 2);
    while (!line.empty() && (line.back() == ' ' || line.back() == ':')) line.pop_back();
    if (!line.empty()) innermost = line;
  }
  return innermost.empty() ? "unknown error" : innermost;
}

}  // namespace

NrrdPointer loadNrrd(const std::filesystem::path& path) {
  NrrdPointer nrrd(nrrdNew(), nrrdNuke);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw FileError(path, "cannot open: no such file");
  if (nrrdLoad(nrrd.get(), path.c_str(), nullptr) != 0) throw FileError(path, "cannot read NRRD: " + teemError());
  return nrrd;
}

ScalarType nrrdScalarType(int nrrdType, const std::filesystem::path& path) {
  switch (nrrdType) {
    case nrrdTypeChar: return ScalarType::Int8;
    case nrrdTypeUChar: return ScalarType::UInt8;
    case nrrdTypeShort: return ScalarType::Int16;
    case nrrdTypeUShort: return ScalarType::UInt16;
    case nrrdTypeInt: return ScalarType::Int32;
    case nrrdTypeUInt: return ScalarType::UInt32;
    case nrrdTypeFloat: return ScalarType::Float32;
    case nrrdTypeDouble: return ScalarType::Float64;
    default: throw FileError(path, "unsupported NRRD voxel type (64-bit integers and blocks are not read)");
  }
}

Volume nrrdGrid(const Nrrd& nrrd, int firstAxis, const std::filesystem::path& path) {
  Volume volume;
  volume.type = nrrdScalarType(nrrd.type, path);
  for (int a = 0; a < 3; ++a) volume.size[a] = static_cast<int>(nrrd.axis[firstAxis + a].size);
  if (nrrd.spaceDim == 3) {
    for (int a = 0; a < 3; ++a) {
      const double* d = nrrd.axis[firstAxis + a].spaceDirection;
      const Eigen::Vector3d step(d[0], d[1], d[2]);
      if (!step.allFinite() || step.norm() == 0.0)
        throw FileError(path, "axis " + std::to_string(firstAxis + a) + " has no valid space direction");
      volume.spacing[a] = step.norm();
      volume.direction.col(a) = step / step.norm();
    }
    for (int k = 0; k < 3; ++k) volume.origin[k] = std::isfinite(nrrd.spaceOrigin[k]) ? nrrd.spaceOrigin[k] : 0.0;
    // Turn other anatomical spaces into LPS by flipping the axes they count the other way.
    Eigen::Vector3d toLps(1, 1, 1);
    switch (nrrd.space) {
      case nrrdSpaceRightAnteriorSuperior: toLps << -1, -1, 1; break;
      case nrrdSpaceLeftAnteriorSuperior: toLps << 1, -1, 1; break;
      case nrrdSpaceLeftPosteriorSuperior: case nrrdSpaceScannerXYZ: case nrrdSpace3DRightHanded: break;
      default: throw FileError(path, "unsupported NRRD space (expected LPS, RAS, LAS or a 3D right-handed space)");
    }
    volume.direction = toLps.asDiagonal() * volume.direction;
    volume.origin = toLps.asDiagonal() * volume.origin;
  } else {
    for (int a = 0; a < 3; ++a) {
      const double s = nrrd.axis[firstAxis + a].spacing;
      volume.spacing[a] = std::isfinite(s) ? s : 1.0;
    }
  }
  return volume;
}

}  // namespace detail

Volume readNrrd(const std::filesystem::path& path) {
  const detail::NrrdPointer nrrd = detail::loadNrrd(path);
  if (nrrd->dim != 3) throw FileError(path, "expected a 3D volume, the NRRD has " + std::to_string(nrrd->dim) + " axes");
  Volume volume = detail::nrrdGrid(*nrrd, 0, path);
  const std::size_t bytes = volume.voxelCount() * bytesPerVoxel(volume.type);
  volume.data.resize(bytes);
  std::memcpy(volume.data.data(), nrrd->data, bytes);
  validateVolume(volume, path.string());
  return volume;
}

void writeNrrd(const std::filesystem::path& path, const Volume& volume) {
  if (lowerCaseExtension(path) != ".nrrd") throw FileError(path, "an NRRD file's name ends in .nrrd");
  validateVolume(volume, path.string());
  static constexpr const char* kTypes[] = {"int8", "uint8", "int16", "uint16", "int32", "uint32", "float", "double"};
  std::ostringstream header;
  header.precision(17);
  header << "NRRD0004\n# written by calvaria\ntype: " << kTypes[static_cast<int>(volume.type)] << "\ndimension: 3\n"
         << "space: left-posterior-superior\nsizes: " << volume.size[0] << ' ' << volume.size[1] << ' ' << volume.size[2]
         << "\nspace directions:";
  const Eigen::Matrix3d steps = volume.voxelToPatient();
  for (int a = 0; a < 3; ++a) header << " (" << steps(0, a) << ',' << steps(1, a) << ',' << steps(2, a) << ')';
  header << "\nkinds: domain domain domain\nendian: little\nencoding: gzip\nspace origin: (" << volume.origin.x() << ','
         << volume.origin.y() << ',' << volume.origin.z() << ")\n\n";
  std::string bytes = header.str();
  bytes += detail::gzipped({reinterpret_cast<const char*>(volume.data.data()), volume.data.size()}, path);
  writeFileAtomically(path, bytes);
}

}  // namespace calvaria
