#include "picture.hpp"

#include "calvaria/planning/io/file_io.hpp"

namespace calvaria::app {

PictureWriter::PictureWriter() : renderer_(gpu_) {}

void PictureWriter::write(const render::Scene& scene, const PictureOptions& options, const std::filesystem::path& file) {
  const float aspect = float(options.width) / float(options.height);
  render::OrbitCamera camera;
  camera.setView(options.view);
  camera.setOrthographic(options.orthographic);
  camera.fitTo(render::sceneBounds(scene), aspect);
  write(scene, camera.cameraView(aspect), options.width, options.height, file);
}

void PictureWriter::write(const render::Scene& scene, const render::CameraView& camera, int width, int height,
                          const std::filesystem::path& file) {
  const render::RgbaImage image = renderer_.render(scene, camera, width, height);
  gpu_.checkValidation();
  writeFileAtomically(file, render::encodePng(image));
}

}  // namespace calvaria::app
