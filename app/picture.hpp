#pragma once
// A Scene drawn from an anatomical view into a PNG file (written atomically).

#include <filesystem>
#include <string>

#include "calvaria/interaction/camera.hpp"
#include "calvaria/interaction/scene.hpp"

namespace calvaria::app {

struct PictureOptions {
  render::AnatomicalView view = render::AnatomicalView::Anterior;
  int width = 1600, height = 1200;
  bool orthographic = false;
};

// Returns the name of the device that drew it.
std::string writePicture(const render::Scene& scene, const PictureOptions& options, const std::filesystem::path& file);

}  // namespace calvaria::app
