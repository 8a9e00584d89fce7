// Turning the bundled skull mask (160 x 232 x 160 voxels) into its closed surface.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace {

void BM_ReadSkullNrrd(benchmark::State& state) {
  const auto path = std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd";
  for (auto _ : state) benchmark::DoNotOptimize(calvaria::readVolume(path).data.data());
}
BENCHMARK(BM_ReadSkullNrrd)->Unit(benchmark::kMillisecond);

void BM_SkullMaskToMesh(benchmark::State& state) {
  const calvaria::Volume mask = calvaria::readVolume(std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd");
  calvaria::MeshFromVolumeOptions options;
  options.iso = 0.5;
  options.largestComponentOnly = true;
  for (auto _ : state) {
    const auto result = calvaria::meshFromVolume(mask, options);
    state.counters["triangles"] = static_cast<double>(result.mesh.F.rows());
  }
}
BENCHMARK(BM_SkullMaskToMesh)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
