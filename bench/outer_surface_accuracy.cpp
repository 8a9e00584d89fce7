// The outer bone surface from slice contours (papers 000 and 002) against the full iso-surface.
//   outer_surface_accuracy
// For the bundled mask (Skull.nrrd), the bundled CT (headsq.mhd, HU + 1024, at 1250) and that CT
// resampled to 512 x 512 x 300 as a hospital scanner writes it: the counts at each filter step, the
// splines' imposed and obtained accuracy (mean ± sd; papers: 0.96 ± 0.09 / 0.67 ± 0.18 mm and
// 0.93 ± 0.14 / 0.80 ± 0.17 mm), quads and triangles against the iso-surface's, the time, and how far
// the outer surface lies from the iso-surface's outer table along rays from the skull's centre. And two
// meshes resliced into contours: another person's skull (assets/meshes/skull.obj) and the mask meshed
// as the demo does, each against itself. headsq.mhd's superior is its -k (the vault at the low slices):
// it is turned over before it is measured.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "calvaria/planning/ct/outer_bone_surface.hpp"
#include "calvaria/planning/ct/outer_table_agreement.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"
#include "dicom_series_writer.hpp"

namespace fs = std::filesystem;
using namespace calvaria;

namespace {

void print(const OuterBoneSurface& surface, const TriMesh& iso, double seconds, double isoSeconds, double voxelMm) {
  const TriMesh outer = surface.mesh.triangulated();
  const Eigen::Vector3d centre = outer.V.colwise().mean().transpose();
  const OuterTableAgreement a = compareWithOuterTable(outer, iso, centre, {20000, voxelMm});
  const OuterBoneSurfaceReport& r = surface.report;
  std::printf("  contours      %d in %d slices -> noise %d, inner %d, small %d removed; loops removed: variant 1 %d, variant 2 %d; "
              "%d outer stitched into %d (300 outer points each, %d rays without bone)\n",
              r.counts.contours, r.counts.slices, r.counts.noiseRemoved, r.counts.innerRemoved, r.counts.smallRemoved,
              r.counts.loopsRemoved[0], r.counts.loopsRemoved[1], r.counts.stitched, r.counts.outerContours, r.raysWithoutBone);
  std::printf("  splines       %d: imposed %.2f ± %.2f mm, obtained %.2f ± %.2f mm, mean deviation %.2f ± %.2f mm, %d missed\n",
              r.slicesUsed, r.imposedMm.mean, r.imposedMm.sd, r.obtainedMm.mean, r.obtainedMm.sd, r.meanDeviationMm.mean,
              r.meanDeviationMm.sd, r.splinesMissingAccuracy);
  std::printf("  mesh          %d quads + %d top triangles (%d triangles) against the iso-surface's %lld triangles\n", r.quads,
              r.capTriangles, r.triangles, static_cast<long long>(iso.F.rows()));
  std::printf("  slices used   %.1f to %.1f mm\n  time          outer surface %.2f s, iso-surface %.2f s\n", r.lowestUsedMm,
              r.highestUsedMm, seconds, isoSeconds);
  std::printf("  outer table   %d of %d rays compared: |outer - iso| median %.2f, mean %.2f, p95 %.2f, max %.2f mm; within one voxel "
              "(%.2f mm) %.1f %%, inside by more %.1f %%, outside by more %.1f %%\n",
              a.compared, a.rays, a.medianMm, a.meanMm, a.p95Mm, a.maximumMm, voxelMm, 100.0 * a.withinTolerance,
              100.0 * a.insideShare, 100.0 * a.outsideShare);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void measure(const char* name, const Volume& volume, double threshold) {
  OuterBoneSurfaceOptions options;
  options.contours.threshold = threshold;
  auto start = std::chrono::steady_clock::now();
  const OuterBoneSurface surface = outerBoneSurface(volume, options);
  const double seconds = secondsSince(start);
  MeshFromVolumeOptions isoOptions;
  isoOptions.iso = threshold;
  isoOptions.largestComponentOnly = true;
  start = std::chrono::steady_clock::now();
  const TriMesh iso = meshFromVolume(volume, isoOptions).mesh;
  const double isoSeconds = secondsSince(start);
  std::printf("\n%s (%d x %d x %d, %.2f x %.2f x %.2f mm, threshold %g)\n", name, volume.size[0], volume.size[1], volume.size[2],
              volume.spacing.x(), volume.spacing.y(), volume.spacing.z(), threshold);
  print(surface, iso, seconds, isoSeconds, volume.spacing.maxCoeff());
}

// A mesh resliced every millimetre, against the mesh itself.
void measure(const char* name, const TriMesh& mesh) {
  const auto start = std::chrono::steady_clock::now();
  const OuterBoneSurface surface = outerBoneSurface(contoursFromMesh(mesh, {Eigen::Vector3d::UnitZ(), 1.0}), {});
  const double seconds = secondsSince(start);
  std::printf("\n%s (%lld triangles, resliced every 1 mm)\n", name, static_cast<long long>(mesh.F.rows()));
  print(surface, mesh, seconds, 0.0, 1.0);
}

}  // namespace

int main() {
  const fs::path assets(CALVARIA_ASSETS);
  measure("Skull.nrrd, mask", readVolume(assets / "volumes" / "Skull.nrrd"), 0.5);
  // headsq's header says its k axis is superior; its anatomy says inferior (the vault at the low
  // slices). Turned over here so that its vault is on top.
  Volume ct = readVolume(assets / "ct" / "headsq.mhd");
  ct.direction.col(2) = -ct.direction.col(2);
  ct.origin.z() += (ct.size[2] - 1) * ct.spacing.z();
  measure("skull.obj, another person's skull (a mesh)", readMesh(assets / "meshes" / "skull.obj"));
  MeshFromVolumeOptions isoOptions;
  isoOptions.iso = 0.5;
  isoOptions.largestComponentOnly = true;
  isoOptions.smoothingSigmaMm = 1.0;
  isoOptions.targetTriangles = 300000;
  measure("Skull.nrrd meshed as the demo does (smoothed, 300k triangles)",
          meshFromVolume(readVolume(assets / "volumes" / "Skull.nrrd"), isoOptions).mesh);
  measure("headsq.mhd, CT", ct, 1250.0);
  measure("headsq.mhd resampled to 512 x 512 x 300", test::resampled(ct, {512, 512, 300}), 1250.0);
}
