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
  const render::RgbaImage image = renderer_.render(scene, camera.cameraView(aspect), options.width, options.height);
  gpu_.checkValidation();
  writeFileAtomically(file, render::encodePng(image));
}

}  // namespace calvaria::app
