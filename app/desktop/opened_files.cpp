#include "opened_files.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/volume_io.hpp"

namespace calvaria::app {
namespace {

bool hasExtension(const std::filesystem::path& path, std::initializer_list<const char*> extensions) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return std::find_if(extensions.begin(), extensions.end(), [&](const char* e) { return extension == e; }) != extensions.end();
}

}  // namespace

OpenRequest classifyOpened(const std::vector<std::string>& paths) {
  OpenRequest request;
  for (const std::string& text : paths) {
    const std::filesystem::path path(text);
    std::error_code ignored;
    if (!std::filesystem::exists(path, ignored)) throw Error(text + ": no such file or folder");
    if (hasExtension(path, {".json"})) {
      if (!request.plan.empty()) throw Error(text + ": open one plan at a time");
      request.plan = text;
    } else if (hasExtension(path, {".stl", ".obj", ".ply"})) {
      request.meshes.push_back(text);
    } else if (isVolumePath(path)) {
      if (!request.scan.empty()) throw Error(text + ": open one scan at a time (" + request.scan + " is the other)");
      request.scan = text;
    } else {
      throw Error(text + (std::filesystem::is_directory(path, ignored) ? ": a folder without DICOM" : ": not a plan (.json), a mesh (.stl, .obj, .ply) or a scan (DICOM, .nrrd, .nii, .mha, .mhd)"));
    }
  }
  if (!request.plan.empty() && (!request.meshes.empty() || !request.scan.empty()))
    throw Error(request.plan + ": a plan opens alone (its CT and meshes are its inputs)");
  if (request.plan.empty() && request.meshes.empty() && request.scan.empty()) throw Error("nothing to open");
  return request;
}

}  // namespace calvaria::app
