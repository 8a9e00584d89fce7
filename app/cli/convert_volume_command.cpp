#include <cstdio>

#include "calvaria/planning/io/volume_io.hpp"
#include "commands.hpp"
#include "mesh_summary.hpp"
#include "volume_choice.hpp"

namespace calvaria::app {

void addConvertVolumeCommand(CLI::App& app) {
  auto* command = app.add_subcommand("convert-volume", "Write a volume (a DICOM series, NIfTI, NRRD, MetaImage) as NRRD, NIfTI or MetaImage");
  command->footer(
      "The grid (size, spacing, origin, LPS direction) is kept exactly; a CT in Hounsfield units is written as\n"
      "int16 HU, so a hospital's series can be archived beside its plan as one file. Examples:\n"
      "  calvaria convert-volume DICOM/ case.nrrd\n"
      "  calvaria convert-volume DICOM/ case.nii.gz --series 1.2.840.113619.2.55.3\n"
      "  calvaria convert-volume segmentation.seg.nrrd skull_mask.nrrd --segment Skull");
  static std::string input, output;
  static VolumeChoice choice;
  command->add_option("INPUT", input, "volume: a DICOM folder or file, .nii, .nii.gz, .nrrd, .nhdr, .seg.nrrd, .mhd, .mha")->required();
  command->add_option("OUTPUT", output, "volume to write: .nrrd, .nii, .nii.gz, .mha or .mhd (beside a .raw)")->required();
  addVolumeChoice(command, choice);
  command->callback([] {
    Volume volume = readVolume(input, choice.options());
    // HU are whole numbers in every scanner's output; int16 holds -32768..32767 HU.
    if (volume.units == VoxelUnits::Hounsfield && volume.type != ScalarType::Int16) volume = convertedTo(volume, ScalarType::Int16);
    writeVolume(output, volume);
    std::printf("%s\n%s", output.c_str(), describeVolume(volume).c_str());
  });
}

}  // namespace calvaria::app
