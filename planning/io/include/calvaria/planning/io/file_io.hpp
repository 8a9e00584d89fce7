#pragma once
// Reading whole files and writing them atomically: a write goes to a temporary file in the same folder,
// is flushed to disk and renamed over the target, so a crash or an error never leaves half a file and
// never destroys the previous version.

#include <filesystem>
#include <string>
#include <string_view>

namespace calvaria {

// The file name's extension in lower case, with its dot (".stl"); formats are chosen by it.
std::string lowerCaseExtension(const std::filesystem::path& path);

// The whole file as bytes. Throws FileError when it cannot be opened or read.
std::string readFileBytes(const std::filesystem::path& path);

// A file mapped read-only into memory: large meshes are parsed in place, without copying them into a
// freshly allocated buffer first (on virtual machines the page faults of that copy cost more than
// the parse). Throws FileError when the file cannot be opened.
class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

// Replaces `path` with `bytes` atomically, creating missing parent folders. Throws FileError.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace calvaria
