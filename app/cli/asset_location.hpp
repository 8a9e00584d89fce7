#pragma once
// Where the bundled data is: $CALVARIA_ASSETS when set, else the source tree's assets/ (compiled in),
// else ../share/calvaria/assets beside an installed executable.

#include <filesystem>

namespace calvaria::app {

std::filesystem::path assetFolder();

}  // namespace calvaria::app
