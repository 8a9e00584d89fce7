#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/ct/outer_bone_surface.hpp"
#include "calvaria/planning/ct/outer_surface_report_object.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "commands.hpp"
#include "positive_number.hpp"
#include "mesh_summary.hpp"
#include "terminal_progress.hpp"
#include "volume_choice.hpp"

namespace calvaria::app {

namespace {

nlohmann::ordered_json outerSurfaceReport(const OuterBoneSurface& surface, const OuterBoneSurfaceOptions& options,
                                          const std::string& output, bool mesh) {
  nlohmann::ordered_json report;
  report["outer_surface"] = output;
  if (!mesh) report["threshold"] = options.contours.threshold;
  const nlohmann::ordered_json figures = outerSurfaceReportObject(surface.report, options);
  report.update(figures);
  report["seconds"] = std::round(surface.report.seconds * 1000.0) / 1000.0;
  return report;
}

}  // namespace

void addOuterSurfaceCommand(CLI::App& app) {
  auto* command = app.add_subcommand("outer-surface", "Build the skull's outer table alone from a CT's slice contours, as a quad mesh");
  command->footer(
      "Papers 000 and 002: contours per axial slice (marching squares at the threshold), inner and small contours\n"
      "removed, the outer contours of a slice stitched into one through a fixed number of outer points, a periodic\n"
      "least-squares spline per slice within the imposed accuracy, and a quad mesh through a fixed number of points\n"
      "per spline, closed at the top. An .obj output keeps the quads; .stl and .ply split each into two triangles.\n"
      "Examples:\n"
      "  calvaria outer-surface Skull.nrrd --out outer.obj --report outer.json                    (a mask)\n"
      "  calvaria outer-surface DICOM/ --out outer.stl --accuracy 0.5 --points 150                (a CT series)\n"
      "  calvaria outer-surface head.mhd --threshold 1250 --from 40 --out vault.stl               (HU + 1024, above z = 40)\n"
      "  calvaria outer-surface skull.stl --slice-spacing 0.5 --out outer.obj                     (a mesh, resliced)");
  static std::string input, output, reportFile;
  static double threshold = 0.0, accuracy = kSplineAccuracyMm, lowest = 0.0, highest = 0.0;
  static int points = kPointsPerSpline, outerPoints = kOuterContourPoints, stride = 1;
  static double sliceSpacing = 1.0;
  static VolumeChoice choice;
  command->add_option("INPUT", input, "volume: a DICOM folder or file, .nii, .nii.gz, .nrrd, .nhdr, .seg.nrrd, .mhd, .mha; or a closed "
                      "skull mesh (.stl, .obj, .ply), resliced axially")->required();
  command->add_option("--slice-spacing", sliceSpacing, "a mesh input: the distance between its axial slices, mm (default 1)")
      ->check(kPositiveNumber);
  auto* thresholdOption = command->add_option("--threshold", threshold, "voxel values above it are bone (default: 300 for a CT in HU, 0.5 for a mask)");
  addVolumeChoice(command, choice);
  command->add_option("--points", points, "points per slice's spline: the quads round the head (default 100)")->check(CLI::Range(8, 2000));
  command->add_option("--outer-points", outerPoints, "outer points stitched per slice (default 300)")->check(CLI::Range(8, 20000));
  command->add_option("--accuracy", accuracy, "imposed maximum deviation of a contour point from its spline, mm (default 1)")
      ->check(kPositiveNumber);
  command->add_option("--stride", stride, "use every N-th slice (default 1: all)")->check(CLI::Range(1, 1000));
  auto* fromOption = command->add_option("--from", lowest, "only slices at or above this height along the slice normal, mm (LPS z for axial slices)");
  auto* toOption = command->add_option("--to", highest, "only slices at or below this height, mm");
  command->add_option("--out", output, "output mesh (.obj keeps the quads; .stl, .ply)")->required();
  command->add_option("--report", reportFile, "also write the counts and the splines' accuracy as JSON");
  static std::string searchRegion;
  command->add_option("--loop-search", searchRegion,
                      "X,Y,Z,R: also remove the largest loop with its start and end in this ball (paper 002's third variant: an "
                      "opening in the cortex too wide for the others), mm");
  command->callback([thresholdOption, fromOption, toOption] {
    meshFormatOf(output);
    const bool meshInput = !isVolumePath(input);
    if (meshInput && thresholdOption->count()) throw FileError(input, "--threshold is for a volume; a mesh is resliced as it is");
    OuterBoneSurfaceOptions options;
    options.contours.sliceStride = stride;
    options.spline.maximumDeviationMm = accuracy;
    options.pointsPerSpline = points;
    options.filter.outerPoints = outerPoints;
    if (!searchRegion.empty()) {
      double x = 0, y = 0, z = 0, r = 0;
      char rest = 0;
      if (std::sscanf(searchRegion.c_str(), "%lf,%lf,%lf,%lf%c", &x, &y, &z, &r, &rest) != 4 || !(r > 0.0) ||
          !std::isfinite(x + y + z + r))
        throw Error("--loop-search: expected X,Y,Z,R in mm with R above 0, not \"" + searchRegion + "\"");
      options.filter.loopSearchCentre = Eigen::Vector3d(x, y, z);
      options.filter.loopSearchRadiusMm = r;
    }
    if (fromOption->count()) options.lowestMm = lowest;
    if (toOption->count()) options.highestMm = highest;
    TerminalProgress progress("outer-surface");
    options.progress = [&](double f, const char* phase) { progress.update(f, phase); };
    OuterBoneSurface surface;
    if (meshInput) {
      const TriMesh mesh = readMesh(input);
      try {
        surface = outerBoneSurface(contoursFromMesh(mesh, {Eigen::Vector3d::UnitZ(), sliceSpacing}), options);
      } catch (const Error& error) {
        throw FileError(input, error.what());
      }
    } else {
      const Volume volume = readVolume(input, choice.options());
      options.contours.threshold = thresholdOption->count() ? threshold : defaultBoneThreshold(volume);
      try {
        surface = outerBoneSurface(volume, options);
      } catch (const Error& error) {
        throw FileError(input, error.what());
      }
    }
    progress.finish();
    if (meshFormatOf(output) == MeshFormat::Obj) writeFileAtomically(output, formatQuadObj(surface.mesh));
    else writeMesh(output, surface.mesh.triangulated());
    if (!reportFile.empty()) writeFileAtomically(reportFile, outerSurfaceReport(surface, options, output, meshInput).dump(2) + "\n");
    const OuterBoneSurfaceReport& r = surface.report;
    std::printf("%s\n  contours         %d in %d slices: %d noise, %d inner, %d small removed, %d loops; %d outer stitched into %d\n"
                "  slices used      %d, from %.1f to %.1f mm along the slice normal (%s)\n"
                "  splines          %d, imposed accuracy %.2f ± %.2f mm, obtained %.2f ± %.2f mm (mean deviation %.2f mm)%s\n"
                "  mesh             %d quads, %d top triangles (%d triangles as STL)\n  time             %.2f s\n",
                output.c_str(), r.counts.contours, r.counts.slices, r.counts.noiseRemoved, r.counts.innerRemoved,
                r.counts.smallRemoved, r.counts.loopsRemoved[0] + r.counts.loopsRemoved[1] + r.counts.loopsRemoved[2], r.counts.stitched,
                r.counts.outerContours, r.slicesUsed, r.lowestUsedMm, r.highestUsedMm,
                r.rangeGiven ? "the range given" : "the regular run: the vault", r.slicesUsed, r.imposedMm.mean, r.imposedMm.sd,
                r.obtainedMm.mean, r.obtainedMm.sd, r.meanDeviationMm.mean,
                r.splinesMissingAccuracy ? fmt::format(", {} missed it", r.splinesMissingAccuracy).c_str() : "", r.quads,
                r.capTriangles, r.triangles, r.seconds);
  });
}

}  // namespace calvaria::app
