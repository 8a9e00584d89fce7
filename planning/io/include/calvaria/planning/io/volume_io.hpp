#pragma once
// Reading volumes: NRRD (.nrrd, .nhdr; raw or gzip, through teem) and MetaImage (.mhd + data file,
// or .mha; raw or zlib-compressed). Spaces given as RAS are turned into LPS. Bad input throws FileError.
// Writing: MetaImage (.mha, header and raw voxels in one file), atomically.

#include <filesystem>

#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

Volume readVolume(const std::filesystem::path& path);

// Whether the file name's extension is one of the volume formats above (case-insensitive).
bool isVolumePath(const std::filesystem::path& path);

Volume readNrrd(const std::filesystem::path& path);
Volume readMetaImage(const std::filesystem::path& path);

// Throws FileError unless the name ends in .mha.
void writeMetaImage(const std::filesystem::path& path, const Volume& volume);

}  // namespace calvaria
