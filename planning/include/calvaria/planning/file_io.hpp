#pragma once
// Reading whole files and writing them atomically: a write goes to a temporary file in the same folder,
// is flushed to disk and renamed over the target, so a crash or an error never leaves half a file and
// never destroys the previous version.

#include <filesystem>
#include <string>
#include <string_view>

namespace calvaria {

// The whole file as bytes. Throws FileError when it cannot be opened or read.
std::string readFileBytes(const std::filesystem::path& path);

// Replaces `path` with `bytes` atomically, creating missing parent folders. Throws FileError.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace calvaria
