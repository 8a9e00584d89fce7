#pragma once
// SHA-256 digests (lower-case hex) that tie a plan to the exact input files it was made with.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace calvaria {

std::string sha256Hex(std::string_view bytes);
std::string sha256Hex(const std::vector<std::string_view>& parts);  // of the parts one after the other
std::string sha256OfFile(const std::filesystem::path& path);  // throws FileError

}  // namespace calvaria
