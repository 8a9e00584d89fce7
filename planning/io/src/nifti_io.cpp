// NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through the NIfTI reference library (nifti2_io reads both).
//
// NIfTI's world is RAS (+x toward the patient's right, +y anterior, +z superior); LPS flips the first
// two axes, so the voxel-to-patient matrix is diag(-1, -1, 1) times NIfTI's.

#include <nifti2_io.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "gzip.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

const Eigen::Matrix3d kRasToLps = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();

struct NiftiImageDeleter {
  void operator()(nifti_image* image) const { nifti_image_free(image); }
};
using NiftiImage = std::unique_ptr<nifti_image, NiftiImageDeleter>;

ScalarType scalarTypeOf(int datatype, const fs::path& path) {
  switch (datatype) {
    case DT_INT8: return ScalarType::Int8;
    case DT_UINT8: return ScalarType::UInt8;
    case DT_INT16: return ScalarType::Int16;
    case DT_UINT16: return ScalarType::UInt16;
    case DT_INT32: return ScalarType::Int32;
    case DT_UINT32: return ScalarType::UInt32;
    case DT_FLOAT32: return ScalarType::Float32;
    case DT_FLOAT64: return ScalarType::Float64;
    default:
      throw FileError(path, std::string("unsupported NIfTI voxel type ") + nifti_datatype_string(datatype) +
                                " (8-32 bit integers and 32/64 bit floats are read)");
  }
}

int datatypeOf(ScalarType type) {
  switch (type) {
    case ScalarType::Int8: return DT_INT8;
    case ScalarType::UInt8: return DT_UINT8;
    case ScalarType::Int16: return DT_INT16;
    case ScalarType::UInt16: return DT_UINT16;
    case ScalarType::Int32: return DT_INT32;
    case ScalarType::UInt32: return DT_UINT32;
    case ScalarType::Float32: return DT_FLOAT32;
    case ScalarType::Float64: return DT_FLOAT64;
  }
  return DT_UNKNOWN;
}

bool isGzipped(const fs::path& path) { return lowerCaseExtension(path) == ".gz"; }

}  // namespace

bool isNiftiPath(const fs::path& path) {
  const std::string name = path.filename().string();
  std::string lower(name.size(), ' ');
  for (std::size_t i = 0; i < name.size(); ++i) lower[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(name[i])));
  return lower.ends_with(".nii") || lower.ends_with(".nii.gz");
}

Volume readNifti(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw FileError(path, "cannot open: no such file");
  nifti_set_debug_level(0);  // the library prints its complaints; ours name the file instead
  const NiftiImage image(nifti_image_read(path.c_str(), 1));
  if (!image) throw FileError(path, "cannot read NIfTI (not a NIfTI-1 or NIfTI-2 file, or truncated)");
  if (!image->data) throw FileError(path, "the NIfTI's voxel data cannot be read (truncated?)");
  if (image->dim[0] < 3 || image->nz < 1) throw FileError(path, "expected a 3D volume, the NIfTI has " + std::to_string(image->dim[0]) + " dimensions");
  for (int d = 4; d <= image->dim[0]; ++d)
    if (image->dim[d] > 1)
      throw FileError(path, "a " + std::to_string(image->dim[0]) + "D NIfTI (" + std::to_string(image->dim[d]) +
                                " along dimension " + std::to_string(d) + "): only one 3D volume is read");
  if (image->nx > INT32_MAX || image->ny > INT32_MAX || image->nz > INT32_MAX) throw FileError(path, "the volume is too large");

  Volume volume;
  volume.size = {static_cast<int>(image->nx), static_cast<int>(image->ny), static_cast<int>(image->nz)};
  volume.type = scalarTypeOf(image->datatype, path);

  // sform (the scanner's or an aligned space) wins over qform, as in every NIfTI reader; with neither
  // (ANALYZE-style files) the voxel sizes alone.
  const nifti_dmat44& m = image->sform_code > 0 ? image->sto_xyz : image->qto_xyz;
  Eigen::Matrix3d affine;
  Eigen::Vector3d offset;
  if (image->sform_code > 0 || image->qform_code > 0) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) affine(r, c) = m.m[r][c];
      offset[r] = m.m[r][3];
    }
  } else {
    affine = Eigen::Vector3d(image->dx, image->dy, image->dz).asDiagonal();
    offset.setZero();
  }
  affine = kRasToLps * affine;
  volume.origin = kRasToLps * offset;
  for (int a = 0; a < 3; ++a) {
    const double length = affine.col(a).norm();
    if (!std::isfinite(length) || length <= 0.0) throw FileError(path, "axis " + std::to_string(a) + " has no valid voxel size");
    volume.spacing[a] = length;
    volume.direction.col(a) = affine.col(a) / length;
  }
  if (!(volume.direction.transpose() * volume.direction).isApprox(Eigen::Matrix3d::Identity(), 1e-4))
    throw FileError(path, "the NIfTI's sform shears the grid (its axes are not perpendicular): not read");

  const std::size_t bytes = volume.voxelCount() * bytesPerVoxel(volume.type);
  volume.data.resize(bytes);
  std::memcpy(volume.data.data(), image->data, bytes);

  // scl_slope 0 means "no scaling"; anything else gives the real values (e.g. HU) as floats.
  if (image->scl_slope != 0.0 && std::isfinite(image->scl_slope) && (image->scl_slope != 1.0 || image->scl_inter != 0.0)) {
    const std::vector<double> stored = voxelValues(volume);
    volume.type = ScalarType::Float32;
    volume.data.resize(volume.voxelCount() * 4);
    for (std::size_t v = 0; v < stored.size(); ++v) {
      const auto x = static_cast<float>(stored[v] * image->scl_slope + image->scl_inter);
      std::memcpy(volume.data.data() + 4 * v, &x, 4);
    }
  }
  validateVolume(volume, path.string());
  return volume;
}

void writeNifti(const fs::path& path, const Volume& volume) {
  if (!isNiftiPath(path)) throw FileError(path, "a NIfTI file's name ends in .nii or .nii.gz");
  validateVolume(volume, path.string());
  const int64_t dims[8] = {3, volume.size[0], volume.size[1], volume.size[2], 1, 1, 1, 1};
  const NiftiImage image(nifti_make_new_nim(dims, datatypeOf(volume.type), 0));
  if (!image) throw FileError(path, "cannot make a NIfTI header");

  const Eigen::Matrix3d affine = kRasToLps * volume.voxelToPatient();
  const Eigen::Vector3d offset = kRasToLps * volume.origin;
  nifti_dmat44 m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.m[r][c] = affine(r, c);
    m.m[r][3] = offset[r];
  }
  m.m[3][3] = 1.0;
  image->sto_xyz = m;
  image->sform_code = NIFTI_XFORM_SCANNER_ANAT;
  image->qform_code = NIFTI_XFORM_SCANNER_ANAT;
  nifti_dmat44_to_quatern(m, &image->quatern_b, &image->quatern_c, &image->quatern_d, &image->qoffset_x, &image->qoffset_y,
                          &image->qoffset_z, &image->dx, &image->dy, &image->dz, &image->qfac);
  image->pixdim[0] = image->qfac;
  image->pixdim[1] = image->dx;
  image->pixdim[2] = image->dy;
  image->pixdim[3] = image->dz;
  image->xyz_units = NIFTI_UNITS_MM;
  image->scl_slope = 1.0;
  image->scl_inter = 0.0;

  nifti_1_header header{};
  if (nifti_convert_nim2n1hdr(image.get(), &header) != 0) throw FileError(path, "cannot make a NIfTI-1 header");
  header.vox_offset = 352.0f;  // the 348-byte header and 4 bytes that say "no extensions"
  std::memcpy(header.magic, "n+1\0", 4);
  std::string bytes(reinterpret_cast<const char*>(&header), sizeof header);
  bytes.append(4, '\0');
  bytes.append(reinterpret_cast<const char*>(volume.data.data()), volume.data.size());  // little-endian, as the header
  writeFileAtomically(path, isGzipped(path) ? detail::gzipped(bytes, path) : bytes);
}

}  // namespace calvaria
