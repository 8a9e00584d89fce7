#pragma once
// Scenes drawn from anatomical views into PNG files (written atomically). One writer keeps its GPU
// device and its renderer, so several pictures of one scene start the device and upload the meshes
// once.

#include <filesystem>
#include <string>

#include "calvaria/scene/camera.hpp"
#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/offscreen_renderer.hpp"

namespace calvaria::app {

struct PictureOptions {
  render::AnatomicalView view = render::AnatomicalView::Anterior;
  int width = 1600, height = 1200;
  bool orthographic = false;
};

class PictureWriter {
 public:
  PictureWriter();
  void write(const render::Scene& scene, const PictureOptions& options, const std::filesystem::path& file);
  // From a camera of the caller's (a CT slice's).
  void write(const render::Scene& scene, const render::CameraView& camera, int width, int height, const std::filesystem::path& file);
  const std::string& deviceName() const { return gpu_.deviceName(); }

 private:
  render::GpuContext gpu_;
  render::OffscreenRenderer renderer_;
};

}  // namespace calvaria::app
