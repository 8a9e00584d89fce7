// Plane cuts of the bundled skull mesh (assets/meshes/skull.obj, 100,000 triangles, solid) and of
// the CT skull as the demo meshes it (300,000 triangles, a shell with outer and inner table): the
// time of one split into two capped sides, and of a cut with a 1 mm kerf into segments, median of 20
// planes through the middle of the skull in random directions.
//   build/release/bench/cut_bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/bone_cut.hpp"
#include "ct_skull.hpp"

namespace {

using namespace calvaria;
using Clock = std::chrono::steady_clock;

template <typename Work>
double medianMilliseconds(int count, Work&& work) {
  std::vector<double> times;
  for (int k = 0; k < count; ++k) {
    const auto start = Clock::now();
    work(k);
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + count / 2, times.end());
  return times[static_cast<std::size_t>(count / 2)];
}

void benchmarkMesh(const char* name, const TriMesh& skull) {
  std::printf("%s (%lld triangles)\n", name, static_cast<long long>(skull.F.rows()));
  const BoundingBox box = boundingBox(skull);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> direction(-1.0, 1.0);
  std::vector<Plane> planes(20);
  for (Plane& plane : planes)
    plane = Plane{0.5 * (box.min + box.max), Eigen::Vector3d(direction(random), direction(random), direction(random)).normalized()};
  std::printf("  %-40s %8.1f ms\n", "split by one plane (with the check)", medianMilliseconds(20, [&](int k) { (void)splitByPlane(skull, planes[k]); }));
  BoneCutOptions saw;
  saw.kerfMm = 1.0;
  std::printf("  %-40s %8.1f ms\n", "cut into segments, 1 mm kerf", medianMilliseconds(20, [&](int k) {
                (void)cutBone(skull, std::span(planes).subspan(static_cast<std::size_t>(k), 1), {}, saw);
              }));
}

}  // namespace

int main() {
  benchmarkMesh("Bundled skull mesh", readMesh(std::filesystem::path(CALVARIA_ASSETS) / "meshes" / "skull.obj"));
  benchmarkMesh("CT skull as the demo meshes it", bench::ctSkull(300000));
  return 0;
}
