// Plane cuts of the bundled skull mesh (assets/meshes/skull.obj, 100,000 triangles, solid) and of
// the CT skull as the demo meshes it (300,000 triangles, a shell with outer and inner table): the
// time of one split into two capped sides, and of a cut with a 1 mm kerf into segments, median of 20
// planes through the middle of the skull in random directions.
//   build/release/bench/cut_bench
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <optional>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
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

void benchmarkMesh(const char* name, const TriMesh& skull, const std::optional<CutPath>& flap = std::nullopt) {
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
  if (!flap) return;
  const SurfaceIndex bone(skull);
  try {
    std::printf("  %-40s %8.1f ms\n", "saw kerf along the flap path", medianMilliseconds(5, [&](int) { (void)sawKerfAlongPath(bone, *flap, 1.0); }));
    std::printf("  %-40s %8.1f ms\n", "cut along the path (kerf and boolean)",
                medianMilliseconds(5, [&](int) { (void)cutBone(skull, {}, std::span(&*flap, 1), saw); }));
  } catch (const Error& error) {
    std::printf("  flap path refused: %s\n", error.what());
  }
}

}  // namespace

int main() {
  benchmarkMesh("Bundled skull mesh", readMesh(std::filesystem::path(CALVARIA_ASSETS) / "meshes" / "skull.obj"));
  // The flap of tests/data/flap_path.json: a closed path 50 mm across on the parietal bone.
  CutPath flap;
  flap.closed = true;
  const nlohmann::json drawn = nlohmann::json::parse(readFileBytes(std::filesystem::path(CALVARIA_TEST_DATA) / "flap_path.json"));
  for (const auto& p : drawn["points"]) flap.points.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  benchmarkMesh("CT skull at 40,000 triangles (tests/data)", readMesh(std::filesystem::path(CALVARIA_TEST_DATA) / "ct_skull_40k.stl"), flap);
  benchmarkMesh("CT skull as the demo meshes it", bench::ctSkull(300000), flap);
  return 0;
}
