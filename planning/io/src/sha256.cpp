#include "calvaria/planning/io/sha256.hpp"

#include <openssl/evp.h>

#include <array>
#include <stdexcept>

#include "calvaria/planning/io/file_io.hpp"

namespace calvaria {

std::string sha256Hex(std::string_view bytes) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("OpenSSL EVP_Digest(SHA-256) failed");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 15];
  }
  return hex;
}

std::string sha256OfFile(const std::filesystem::path& path) { return sha256Hex(readFileBytes(path)); }

}  // namespace calvaria
