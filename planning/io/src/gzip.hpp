#pragma once
// gzip compression of a whole file's bytes (NIfTI's .nii.gz, NRRD's gzip encoding), through zlib.

#include <zlib.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "calvaria/planning/common/error.hpp"

namespace calvaria::detail {

inline std::string gzipped(std::string_view bytes, const std::filesystem::path& path) {
  z_stream stream{};
  if (deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw FileError(path, "cannot start gzip compression");
  std::string out(deflateBound(&stream, static_cast<uLong>(bytes.size())), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw FileError(path, "gzip compression failed");
  return out;
}

}  // namespace calvaria::detail
