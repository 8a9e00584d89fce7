#include "asset_location.hpp"

#include <unistd.h>

#include <cstdlib>

#include "calvaria/planning/common/error.hpp"

namespace calvaria::app {

std::filesystem::path assetFolder() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* fromEnvironment = std::getenv("CALVARIA_ASSETS")) return fromEnvironment;
  if (fs::is_directory(CALVARIA_SOURCE_ASSETS, ec)) return CALVARIA_SOURCE_ASSETS;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed = executable.parent_path().parent_path() / "share" / "calvaria" / "assets";
  if (!ec && fs::is_directory(installed, ec)) return installed;
  throw Error("cannot find the bundled assets folder; set CALVARIA_ASSETS to the assets/ folder of Calvaria");
}

}  // namespace calvaria::app
