#include <chrono>
#include <cstdio>

#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"
#include "commands.hpp"
#include "mesh_summary.hpp"
#include "terminal_progress.hpp"

namespace calvaria::app {

void addMeshFromVolumeCommand(CLI::App& app) {
  auto* command = app.add_subcommand("mesh-from-volume", "Extract the bone surface of a CT or mask as a closed mesh");
  command->footer(
      "Voxels above the iso value are bone. The surface is closed and consistently oriented even where bone\n"
      "touches the edge of the volume. Examples:\n"
      "  calvaria mesh-from-volume Skull.nrrd --iso 0.5 --largest-component --out skull.stl     (a mask)\n"
      "  calvaria mesh-from-volume head.mhd --iso 1250 --min-component-volume 100 --out bone.stl  (a CT)");
  static std::string input, output;
  static double iso = 0.5, minVolume = 0.0, smooth = 0.0;
  static bool largest = false;
  static std::size_t triangles = 0;
  command->add_option("VOLUME", input, "volume (.nrrd, .nhdr, .mhd, .mha)")->required();
  command->add_option("--iso", iso, "threshold: voxel values above it are inside (default 0.5, for masks)");
  command->add_option("--smooth", smooth, "Gaussian smoothing sigma in mm before extraction (0: none; 0.5-1 for masks)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--triangles", triangles, "simplify to at most this many triangles (0: keep all)");
  command->add_option("--out", output, "output mesh (.stl, .obj, .ply)")->required();
  command->add_flag("--largest-component", largest, "keep only the piece that encloses the most volume");
  command->add_option("--min-component-volume", minVolume, "drop pieces enclosing less than this many mm³")
      ->check(CLI::NonNegativeNumber);
  command->callback([] {
    meshFormatOf(output);
    const auto start = std::chrono::steady_clock::now();
    const Volume volume = readVolume(input);
    TerminalProgress progress("mesh-from-volume");
    MeshFromVolumeOptions options;
    options.iso = iso;
    options.largestComponentOnly = largest;
    options.smoothingSigmaMm = smooth;
    options.targetTriangles = triangles;
    options.minComponentVolume = minVolume;
    options.progress = [&](double f) { progress.update(f); };
    const MeshFromVolumeResult result = meshFromVolume(volume, options);
    progress.finish();
    writeMesh(output, result.mesh);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s\n%s  pieces kept      %d of %d\n  time             %.2f s\n", output.c_str(),
                describeMesh(meshStatistics(result.mesh)).c_str(), result.componentsKept, result.componentsFound, seconds);
  });
}

}  // namespace calvaria::app
