// Frame times of the renderer on lavapipe (or the GPU CALVARIA_GPU names), median of 50 frames after
// 3 warm-up frames, for the bundled CT skull meshed as the demo does (300,000 triangles) and at
// 1,000,000 triangles: at 1280x720, and for two eyes of 1832x1920 in one multiview pass. Each row is
// compared, in the same run, with a plain single-pass Lambert renderer of the same mesh
// (lambert_baseline.hpp), their frames alternating; the renderer with everything switched off should
// stay within 1.2x of it. For the eyes the baseline is one multiview pass too; the ratio to two
// plain passes, one per eye, follows in brackets.
// The last column is the CPU part of a frame (scene walk, uploads, overlay layout, recording), also
// for a 20-object scene.
//   build/release/bench/render_bench [FRAMES [desktop|headset]]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "calvaria/scene/camera.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/interaction/slice_scene.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/volume_slice.hpp"
#include "calvaria/planning/cutting/plane_section.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/offscreen_renderer.hpp"
#include "ct_skull.hpp"
#include "lambert_baseline.hpp"

namespace {

using namespace calvaria;

int frames = 50;
bool desktopOnly = false;  // second argument "desktop": skip the headset rows
bool headsetOnly = false;  // second argument "headset": skip the desktop rows

using bench::ctSkull;

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

struct Measured {
  double frame = 0.0, cpu = 0.0;  // median milliseconds
  std::vector<double> ratios;     // per baseline: median of the frame-by-frame ratios to it
};

// With baselines, the renderer's frames alternate with the baselines', so that the machine's drift
// (this VM's speed varies by tens of percent over minutes) falls on all alike; each ratio is taken
// frame by frame.
Measured measure(const std::function<render::FrameTiming()>& frame, const std::vector<std::function<double()>>& baselines = {}) {
  for (int k = 0; k < 3; ++k) {  // the first frames compile shaders and upload
    frame();
    for (const auto& baseline : baselines) baseline();
  }
  std::vector<double> total, cpu;
  std::vector<std::vector<double>> ratios(baselines.size());
  for (int k = 0; k < frames; ++k) {
    const render::FrameTiming timing = frame();
    total.push_back(timing.cpuMilliseconds + timing.gpuWaitMilliseconds);
    cpu.push_back(timing.cpuMilliseconds);
    for (std::size_t b = 0; b < baselines.size(); ++b) ratios[b].push_back(total.back() / baselines[b]());
  }
  Measured measured{median(total), median(cpu), {}};
  for (const std::vector<double>& ratio : ratios) measured.ratios.push_back(median(ratio));
  return measured;
}

// The first ratio is the row's own; a second (the headset's) is to the two-pass baseline.
void row(const char* name, const Measured& measured) {
  std::printf("  %-42s %9.1f ms", name, measured.frame);
  if (measured.ratios.empty()) std::printf("       ");
  else std::printf("  %5.2fx", measured.ratios[0]);
  if (measured.ratios.size() > 1) std::printf(" (%4.2fx two passes)", measured.ratios[1]);
  std::printf("  cpu %6.3f ms\n", measured.cpu);
}

// The features one at a time on top of a plain opaque skull, then all together.
struct Feature {
  const char* name;
  bool multisample;
  std::function<void(render::Scene&)> apply;
};

void addOverlays(render::Scene& scene, const TriMesh& skull) {
  const Eigen::Vector3d centre = skull.V.colwise().mean().transpose();
  for (int k = 0; k < 100; ++k)
    scene.markers.push_back({interaction::toGlm(centre) + glm::vec3(float(k % 10) * 6.0f - 30.0f, -90.0f, float(k / 10) * 6.0f), {1, 0.2f, 0.2f}, 1.5f});
  const Plane plane{centre, Eigen::Vector3d::UnitX()};
  scene.planes.push_back({interaction::toGlm(centre), glm::vec3(1, 0, 0), 200.0f});
  for (render::Polyline& curve : interaction::sectionPolylines(planeSection(skull, plane), {0.3f, 1.0f, 1.0f})) scene.polylines.push_back(curve);
  scene.labels.push_back({interaction::toGlm(centre), "30.0 mm"});
  scene.gizmo = render::Gizmo{interaction::toGlm(centre), glm::mat3(1.0f), 40.0f, true, 0, 0b111u};
}

void benchmarkMesh(const render::GpuContext& gpu, const char* title, const TriMesh& skull) {
  render::Scene plain;
  plain.meshes.resize(1);
  const std::shared_ptr<render::MeshData> data = interaction::meshData(skull);
  for (const glm::vec3& p : data->positions) data->scalars.push_back(p.z);  // height, for the colour map
  plain.meshes[0].mesh = data;
  plain.meshes[0].closed = true;
  const float low = float(skull.V.col(2).minCoeff()), high = float(skull.V.col(2).maxCoeff());
  const Eigen::Vector3d centre = skull.V.colwise().mean().transpose();
  // The CT the skull was meshed from, for its three slices through the middle (a slice view).
  const Volume mask = readVolume(std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd");
  const std::shared_ptr<const render::VolumeImage> ctImage = interaction::volumeImage(mask);
  const auto addSlices = [&](render::Scene& s) {
    s.volume = ctImage;
    for (const SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal})
      s.slices.push_back(interaction::sceneSlice(middleSlice(mask, axis), maskWindow()));
  };

  const std::vector<Feature> features = {
      {"renderer, everything off", false, [](render::Scene&) {}},
      {"+ 4 samples per pixel", true, [](render::Scene&) {}},
      {"+ see-through bone (35 %)", false, [](render::Scene& s) { s.meshes[0].opacity = 0.35f; }},
      {"+ section view, capped", false,
       [&](render::Scene& s) { s.section = render::SectionPlane{interaction::toGlm(centre), glm::vec3(1, 0, 0)}; }},
      {"+ colour map with legend", false,
       [&](render::Scene& s) {
         s.meshes[0].colouring = render::ScalarColouring{render::ColourMap::Viridis, low, high};
         s.legend = render::Legend{*s.meshes[0].colouring, "height (mm)"};
       }},
      {"+ overlays (100 markers, plane, curve)", false, [&](render::Scene& s) { addOverlays(s, skull); }},
      {"+ three CT slices (3D texture)", false, addSlices},
      {"+ three 2D slice views (240 px)", false,
       [&](render::Scene& s) {
         s.volume = ctImage;
         float x = 10.0f;
         for (const SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
           render::VolumeSlice view = interaction::sceneSlice(middleSlice(mask, axis), maskWindow());
           view.onScreen = glm::vec4(x, 470.0f, x + 240.0f, 710.0f);  // the viewer's views, along the bottom
           s.slices.push_back(view);
           x += 250.0f;
         }
       }},
      {"all of the above", true,
       [&](render::Scene& s) {
         s.meshes[0].opacity = 0.35f;
         s.section = render::SectionPlane{interaction::toGlm(centre), glm::vec3(1, 0, 0)};
         s.meshes[0].colouring = render::ScalarColouring{render::ColourMap::Viridis, low, high};
         s.legend = render::Legend{*s.meshes[0].colouring, "height (mm)"};
         addOverlays(s, skull);
       }},
  };

  render::OrbitCamera orbit;
  orbit.setView(render::AnatomicalView::Left);
  orbit.fitTo(render::sceneBounds(plain));
  std::printf("%s (%lld triangles)\n", title, static_cast<long long>(skull.F.rows()));

  // Desktop: 1280x720.
  if (!headsetOnly) {
    const render::CameraView view = orbit.cameraView(1280.0f / 720.0f);
    bench::LambertBaseline baseline(gpu, *plain.meshes[0].mesh, {1280, 720}, 1);
    const glm::mat4 viewProjection = view.projection * view.view;
    const auto baseFrame = [&] { return baseline.drawFrame(std::span(&viewProjection, 1)); };
    row("1280x720 Lambert baseline", measure([&] { return render::FrameTiming{0.0, baseFrame()}; }));
    for (const Feature& feature : features) {
      render::Scene scene = plain;
      feature.apply(scene);
      render::OffscreenRenderer renderer(gpu, feature.multisample);
      row(feature.name, measure([&] { return renderer.drawFrame(scene, std::span(&view, 1), 1280, 720); }, {baseFrame}));
    }
  }
  // Headset: two eyes of 1832x1920, 64 mm apart.
  if (!desktopOnly) {
    const render::CameraView centreView = orbit.cameraView(1832.0f / 1920.0f);
    std::array<render::CameraView, 2> eyes{centreView, centreView};
    eyes[0].view = glm::translate(glm::mat4(1.0f), glm::vec3(32.0f, 0, 0)) * centreView.view;
    eyes[1].view = glm::translate(glm::mat4(1.0f), glm::vec3(-32.0f, 0, 0)) * centreView.view;
    const std::array<glm::mat4, 2> viewProjections{eyes[0].projection * eyes[0].view, eyes[1].projection * eyes[1].view};
    // The yardstick is the same technique, one multiview pass; two passes, one per eye, are measured
    // too, because on lavapipe multiview itself costs against them.
    bench::LambertBaseline multiview(gpu, *plain.meshes[0].mesh, {1832, 1920}, 2, bench::LambertBaseline::Stereo::Multiview);
    bench::LambertBaseline twoPasses(gpu, *plain.meshes[0].mesh, {1832, 1920}, 2, bench::LambertBaseline::Stereo::TwoPasses);
    const auto multiviewFrame = [&] { return multiview.drawFrame(viewProjections); };
    const auto twoPassFrame = [&] { return twoPasses.drawFrame(viewProjections); };
    row("2x1832x1920 Lambert baseline (multiview)", measure([&] { return render::FrameTiming{0.0, multiviewFrame()}; }, {twoPassFrame}));
    for (const Feature* feature : {&features.front(), &features.back()}) {
      render::Scene scene = plain;
      feature->apply(scene);
      render::OffscreenRenderer renderer(gpu, feature->multisample);
      const std::string name = std::string("multiview: ") + feature->name;
      row(name.c_str(), measure([&] { return renderer.drawFrame(scene, eyes, 1832, 1920); }, {multiviewFrame, twoPassFrame}));
    }
  }
}

// The CPU side of a frame with 20 objects (the skull at 10,000 triangles and 19 implant-sized balls).
void benchmarkTwentyObjects(const render::GpuContext& gpu) {
  render::Scene scene;
  scene.meshes.resize(20);
  scene.meshes[0].mesh = interaction::meshData(ctSkull(10000));
  for (int k = 1; k < 20; ++k) {
    scene.meshes[k].mesh = interaction::meshData(sphereMesh(Eigen::Vector3d(30.0 * k, 0.0, 500.0), 12.0, 24, 48));
    scene.meshes[k].transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, float(k)));
    scene.meshes[k].opacity = k % 2 ? 1.0f : 0.5f;
  }
  render::OrbitCamera orbit;
  orbit.setView(render::AnatomicalView::Anterior);
  orbit.fitTo(render::sceneBounds(scene));
  const render::CameraView view = orbit.cameraView(1280.0f / 720.0f);
  render::OffscreenRenderer renderer(gpu, false);
  const Measured measured = measure([&] { return renderer.drawFrame(scene, std::span(&view, 1), 1280, 720); });
  std::printf("20 objects (10 see-through), 1280x720\n");
  row("renderer", measured);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) frames = std::max(1, std::atoi(argv[1]));
  if (argc > 2) desktopOnly = std::string(argv[2]) == "desktop";
  if (argc > 2) headsetOnly = std::string(argv[2]) == "headset";
  const render::GpuContext gpu;
  std::printf("device: %s; median of %d frames\n", gpu.deviceName().c_str(), frames);
  {
    // The device's first second is slower (its threads start, code is compiled): spend it here.
    render::Scene scene;
    scene.meshes.resize(1);
    scene.meshes[0].mesh = interaction::meshData(sphereMesh(Eigen::Vector3d::Zero(), 50.0, 256, 512));
    render::OrbitCamera orbit;
    orbit.fitTo(render::sceneBounds(scene));
    const render::CameraView view = orbit.cameraView(1280.0f / 720.0f);
    render::OffscreenRenderer renderer(gpu, false);
    for (int k = 0; k < 20; ++k) renderer.drawFrame(scene, std::span(&view, 1), 1280, 720);
  }
  benchmarkMesh(gpu, "CT skull as the demo meshes it", ctSkull(300000));
  benchmarkMesh(gpu, "CT skull, finer", ctSkull(1000000));
  if (!headsetOnly) benchmarkTwentyObjects(gpu);
}
