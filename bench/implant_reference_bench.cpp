// The first steps of implant design on the bundled CT skull (300k triangles, as the demo makes it):
// cutting a defect, finding the mid-sagittal plane, and fitting the mirrored and sphere references.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/reference_surface.hpp"
#include "calvaria/planning/implant/symmetry_plane.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace {

// A left parietal defect of radius 30 mm on the skull of the demo.
const calvaria::DefectSpec& parietalDefect() {
  static const calvaria::DefectSpec spec = [] {
    calvaria::DefectSpec s;
    s.centre = Eigen::Vector3d(375.0, -40.0, 495.0);
    s.radius = 30.0;
    return s;
  }();
  return spec;
}

const calvaria::TriMesh& skull() {
  static const calvaria::TriMesh mesh = [] {
    calvaria::MeshFromVolumeOptions options;
    options.iso = 0.5;
    options.smoothingSigmaMm = 1.0;
    options.largestComponentOnly = true;
    options.targetTriangles = 300000;
    return calvaria::meshFromVolume(
               calvaria::readVolume(std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd"), options)
        .mesh;
  }();
  return mesh;
}

const calvaria::TriMesh& defectiveSkull() {
  static const calvaria::TriMesh mesh = calvaria::makeDefect(skull(), parietalDefect()).defective;
  return mesh;
}

void BM_CutDefect(benchmark::State& state) {
  skull();  // made once, outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(calvaria::makeDefect(skull(), parietalDefect()).removedVolume);
}
BENCHMARK(BM_CutDefect)->Unit(benchmark::kMillisecond);

void BM_SymmetryPlane(benchmark::State& state) {
  defectiveSkull();  // made once, outside the timing
  calvaria::SymmetryPlaneOptions options;
  options.excludeCentre = parietalDefect().centre;
  options.excludeRadius = parietalDefect().radius + 5.0;
  for (auto _ : state) {
    const auto result = calvaria::estimateSymmetryPlane(defectiveSkull(), options);
    state.counters["rms_mm"] = result.rmsDistance;
  }
}
BENCHMARK(BM_SymmetryPlane)->Unit(benchmark::kMillisecond);

void BM_MirroredTemplate(benchmark::State& state) {
  calvaria::SymmetryPlaneOptions options;
  options.excludeCentre = parietalDefect().centre;
  options.excludeRadius = parietalDefect().radius + 5.0;
  const calvaria::Plane plane = calvaria::estimateSymmetryPlane(defectiveSkull(), options).plane;
  const calvaria::DefectRegion region{parietalDefect().centre, parietalDefect().radius, 20.0};
  for (auto _ : state) {
    const auto result = calvaria::mirroredReference(defectiveSkull(), plane, region);
    state.counters["ring_rms_mm"] = result.rmsOnRing;
    state.counters["iterations"] = result.iterations;
  }
}
BENCHMARK(BM_MirroredTemplate)->Unit(benchmark::kMillisecond);

void BM_SphereTemplate(benchmark::State& state) {
  const calvaria::DefectRegion region{parietalDefect().centre, parietalDefect().radius, 20.0};
  for (auto _ : state) {
    const auto result = calvaria::sphereReference(defectiveSkull(), region);
    state.counters["fit_rms_mm"] = result.sphere.rmsResidual;
  }
}
BENCHMARK(BM_SphereTemplate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
