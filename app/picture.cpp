#include "picture.hpp"

#include "calvaria/planning/file_io.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/offscreen_renderer.hpp"

namespace calvaria::app {

std::string writePicture(const render::Scene& scene, const PictureOptions& options, const std::filesystem::path& file) {
  render::OrbitCamera camera;
  camera.setView(options.view);
  camera.setOrthographic(options.orthographic);
  camera.fitTo(render::sceneBounds(scene), float(options.width) / float(options.height));
  const render::GpuContext gpu;
  render::OffscreenRenderer renderer(gpu);
  const render::RgbaImage image =
      renderer.render(scene, camera.cameraView(float(options.width) / float(options.height)), options.width, options.height);
  gpu.checkValidation();
  writeFileAtomically(file, render::encodePng(image));
  return gpu.deviceName();
}

}  // namespace calvaria::app
