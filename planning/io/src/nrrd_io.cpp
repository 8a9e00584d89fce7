// NRRD through teem, which handles raw, gzip and detached-header (.nhdr) variants.

#include <teem/nrrd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/volume_io.hpp"

namespace calvaria {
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

ScalarType scalarTypeOf(int nrrdType, const std::filesystem::path& path) {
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

}  // namespace

Volume readNrrd(const std::filesystem::path& path) {
  std::unique_ptr<Nrrd, Nrrd* (*)(Nrrd*)> nrrd(nrrdNew(), nrrdNuke);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw FileError(path, "cannot open: no such file");
  if (nrrdLoad(nrrd.get(), path.c_str(), nullptr) != 0) throw FileError(path, "cannot read NRRD: " + teemError());
  if (nrrd->dim != 3) throw FileError(path, "expected a 3D volume, the NRRD has " + std::to_string(nrrd->dim) + " axes");

  Volume volume;
  volume.type = scalarTypeOf(nrrd->type, path);
  for (int a = 0; a < 3; ++a) volume.size[a] = static_cast<int>(nrrd->axis[a].size);

  if (nrrd->spaceDim == 3) {
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d step(nrrd->axis[a].spaceDirection[0], nrrd->axis[a].spaceDirection[1],
                                 nrrd->axis[a].spaceDirection[2]);
      if (!step.allFinite() || step.norm() == 0.0)
        throw FileError(path, "axis " + std::to_string(a) + " has no valid space direction");
      volume.spacing[a] = step.norm();
      volume.direction.col(a) = step / step.norm();
    }
    for (int k = 0; k < 3; ++k) volume.origin[k] = std::isfinite(nrrd->spaceOrigin[k]) ? nrrd->spaceOrigin[k] : 0.0;
    // Turn other anatomical spaces into LPS by flipping the axes they count the other way.
    Eigen::Vector3d toLps(1, 1, 1);
    switch (nrrd->space) {
      case nrrdSpaceRightAnteriorSuperior: toLps << -1, -1, 1; break;
      case nrrdSpaceLeftAnteriorSuperior: toLps << 1, -1, 1; break;
      case nrrdSpaceLeftPosteriorSuperior: case nrrdSpaceScannerXYZ: case nrrdSpace3DRightHanded: break;
      default: throw FileError(path, "unsupported NRRD space (expected LPS, RAS, LAS or a 3D right-handed space)");
    }
    volume.direction = toLps.asDiagonal() * volume.direction;
    volume.origin = toLps.asDiagonal() * volume.origin;
  } else {
    for (int a = 0; a < 3; ++a) volume.spacing[a] = std::isfinite(nrrd->axis[a].spacing) ? nrrd->axis[a].spacing : 1.0;
  }

  const std::size_t bytes = volume.voxelCount() * bytesPerVoxel(volume.type);
  volume.data.resize(bytes);
  std::memcpy(volume.data.data(), nrrd->data, bytes);
  validateVolume(volume, path.string());
  return volume;
}

}  // namespace calvaria
