// How soon the implant is made again after a marker drag, on the bundled CT skull as the demo meshes
// it (300,000 triangles) with the demo's 30 mm left parietal craniectomy: the first design (the
// template fitted: symmetry plane, mirroring), then 20 marker moves of 1 mm along the template,
// each asked for and waited on (the latency a surgeon sees after letting go of a marker), then 10
// drags of 30 frames with a request every frame as the viewer makes them (latency from the last
// frame; the requests in between are dropped), and what one request costs the frame itself.
//   build/release/bench/implant_preview_bench [TRIANGLES]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "calvaria/interaction/implant_preview.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "ct_skull.hpp"

namespace {

using namespace calvaria;
using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> values, double share) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(share * double(values.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  const long long triangles = argc > 1 ? std::atoll(argv[1]) : 300000;
  DefectSpec spec;
  spec.centre = Eigen::Vector3d(350.1, -3.7, 525.8);
  spec.radius = 30.0;
  spec.cylinderHalfLength = 30.0;
  const auto skull = std::make_shared<const TriMesh>(makeDefect(bench::ctSkull(triangles), spec).defective);
  std::printf("CT skull with a %.0f mm defect: %lld triangles\n", spec.radius, static_cast<long long>(skull->faceCount()));

  interaction::ImplantPreview preview;
  ImplantDesignOptions options;
  options.defectCentre = spec.centre;
  const interaction::PreviewResult first = preview.waitFor(preview.request(skull, options, {"ct", {}, {}, {}, {}, {}}));
  if (!first.design) {
    std::printf("the first design failed: %s\n", first.problem.c_str());
    return 1;
  }
  std::printf("first design (template fitted): %.2f s, %zu markers, %.0f mm3\n", first.seconds, first.design->markers.size(),
              first.design->solid.volume);

  std::vector<ImplantMarker> markers = first.design->markers;
  std::size_t surface = 0;
  while (surface < markers.size() && markers[surface].kind != MarkerKind::Surface) ++surface;
  const SurfaceIndex onTemplate(first.design->referenceMesh);
  const Eigen::Vector3d u = first.design->patch.u, v = first.design->patch.v;
  const auto slide = [&](double mm, const Eigen::Vector3d& along) {
    markers[surface].position = onTemplate.closestPoint(markers[surface].position + mm * along)->point;
    options.markers = markers;
  };

  std::vector<double> afterMove, requestMicros;
  int failed = 0;
  for (int k = 0; k < 20; ++k) {
    slide(k % 2 ? -1.0 : 1.0, k % 4 < 2 ? u : v);
    const auto asked = Clock::now();
    const std::uint64_t number = preview.request(skull, options, {"ct", {}, {}, {}, {}, {}});
    requestMicros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - asked).count());
    const interaction::PreviewResult result = preview.waitFor(number);
    if (!result.design) ++failed;
    afterMove.push_back(result.seconds * 1000.0);
  }
  std::printf("after one marker move: median %.0f ms, p90 %.0f ms, max %.0f ms (%d of 20 failed)\n", percentile(afterMove, 0.5),
              percentile(afterMove, 0.9), percentile(afterMove, 1.0), failed);

  std::vector<double> afterDrag;
  int designed = 0;
  for (int drag = 0; drag < 10; ++drag) {
    std::uint64_t number = 0;
    for (int frame = 0; frame < 30; ++frame) {
      slide(0.2, drag % 2 ? u : -u);
      number = preview.request(skull, options, {"ct", {}, {}, {}, {}, {}});
      if (preview.take()) ++designed;
      std::this_thread::sleep_for(std::chrono::milliseconds(16));
    }
    afterDrag.push_back(preview.waitFor(number).seconds * 1000.0);
  }
  std::printf("after a 30-frame drag (60 Hz): median %.0f ms, p90 %.0f ms from the last frame; %.1f designs finished during each drag\n",
              percentile(afterDrag, 0.5), percentile(afterDrag, 0.9), designed / 10.0);
  std::printf("one request on the frame: median %.1f us, max %.1f us\n", percentile(requestMicros, 0.5), percentile(requestMicros, 1.0));
  return 0;
}
