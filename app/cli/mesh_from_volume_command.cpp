#include <chrono>
#include <cstdio>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"
#include "commands.hpp"
#include "mesh_summary.hpp"
#include "terminal_progress.hpp"
#include "volume_choice.hpp"

namespace calvaria::app {

void addMeshFromVolumeCommand(CLI::App& app) {
  auto* command = app.add_subcommand("mesh-from-volume", "Extract the bone surface of a CT or mask as a closed mesh");
  command->footer(
      "Voxels above the iso value are bone: by default 300 HU for a CT in Hounsfield units (a DICOM CT, or a\n"
      "volume whose values reach -500 HU), 0.5 for a mask. The surface is closed and consistently oriented even\n"
      "where bone touches the edge of the volume. Examples:\n"
      "  calvaria mesh-from-volume Skull.nrrd --largest-component --out skull.stl                 (a mask)\n"
      "  calvaria mesh-from-volume DICOM/ --bone --largest-component --out skull.stl              (a CT series)\n"
      "  calvaria mesh-from-volume head.mhd --iso 1250 --min-component-volume 100 --out bone.stl  (a CT stored as HU + 1024)");
  static std::string input, output;
  static double iso = 0.0, minVolume = 0.0, smooth = 0.0;
  static bool largest = false, bone = false;
  static VolumeChoice choice;
  static std::size_t triangles = 0;
  command->add_option("VOLUME", input, "volume: a DICOM folder or file, .nii, .nii.gz, .nrrd, .nhdr, .seg.nrrd, .mhd, .mha")->required();
  auto* isoOption = command->add_option("--iso", iso, "threshold: voxel values above it are inside (default: 300 for a CT in HU, 0.5 for a mask)");
  command->add_flag("--bone", bone, "threshold a CT at bone, 300 HU (refused for a volume not in HU)")->excludes(isoOption);
  addVolumeChoice(command, choice);
  command->add_option("--smooth", smooth, "Gaussian smoothing sigma in mm before extraction (0: none; 0.5-1 for masks)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--triangles", triangles, "simplify to at most this many triangles (0: keep all)");
  command->add_option("--out", output, "output mesh (.stl, .obj, .ply)")->required();
  command->add_flag("--largest-component", largest, "keep only the piece that encloses the most volume");
  command->add_option("--min-component-volume", minVolume, "drop pieces enclosing less than this many mm³")
      ->check(CLI::NonNegativeNumber);
  command->callback([isoOption] {
    meshFormatOf(output);
    const auto start = std::chrono::steady_clock::now();
    const Volume volume = readVolume(input, choice.options());
    if (bone && volume.units != VoxelUnits::Hounsfield)
      throw FileError(input, "--bone thresholds a CT in Hounsfield units; this volume's values are not HU: give --iso");
    TerminalProgress progress("mesh-from-volume");
    MeshFromVolumeOptions options;
    options.iso = isoOption->count() ? iso : defaultBoneThreshold(volume);
    options.largestComponentOnly = largest;
    options.smoothingSigmaMm = smooth;
    options.targetTriangles = triangles;
    options.minComponentVolume = minVolume;
    options.progress = [&](double f) { progress.update(f); };
    const MeshFromVolumeResult result = meshFromVolume(volume, options);
    progress.finish();
    writeMesh(output, result.mesh);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s\n%s  threshold        %g%s\n  pieces kept      %d of %d\n  time             %.2f s\n", output.c_str(),
                describeMesh(meshStatistics(result.mesh)).c_str(), options.iso,
                volume.units == VoxelUnits::Hounsfield ? " HU" : "", result.componentsKept, result.componentsFound, seconds);
  });
}

}  // namespace calvaria::app
