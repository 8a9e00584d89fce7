// Loading and analysing large meshes: a 1-million-triangle binary STL must load (parse + weld) in well
// under a second.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "synthetic_meshes.hpp"

namespace {

namespace fs = std::filesystem;

// A UV sphere of 1,000,000 triangles: 2 * segments * (rings - 1) = 2 * 1000 * 500.
const fs::path& millionTriangleStl() {
  static const fs::path path = [] {
    const fs::path file = fs::temp_directory_path() / ("calvaria_bench_" + std::to_string(::getpid()) + ".stl");
    calvaria::writeMesh(file, calvaria::testing::uvSphere(80.0, 501, 1000));
    return file;
  }();
  return path;
}

void BM_ReadBinaryStl1M(benchmark::State& state) {
  const fs::path& file = millionTriangleStl();
  for (auto _ : state) {
    calvaria::TriMesh mesh = calvaria::readMesh(file);
    benchmark::DoNotOptimize(mesh.V.data());
    state.counters["triangles"] = static_cast<double>(mesh.F.rows());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(fs::file_size(file)));
}
BENCHMARK(BM_ReadBinaryStl1M)->Unit(benchmark::kMillisecond);

void BM_WriteBinaryStl1M(benchmark::State& state) {
  const calvaria::TriMesh mesh = calvaria::readMesh(millionTriangleStl());
  const fs::path out = fs::temp_directory_path() / ("calvaria_bench_out_" + std::to_string(::getpid()) + ".stl");
  for (auto _ : state) calvaria::writeMesh(out, mesh);
  fs::remove(out);
}
BENCHMARK(BM_WriteBinaryStl1M)->Unit(benchmark::kMillisecond);

void BM_MeshStatistics1M(benchmark::State& state) {
  const calvaria::TriMesh mesh = calvaria::readMesh(millionTriangleStl());
  for (auto _ : state) benchmark::DoNotOptimize(calvaria::meshStatistics(mesh));
}
BENCHMARK(BM_MeshStatistics1M)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove(millionTriangleStl());
  return 0;
}
