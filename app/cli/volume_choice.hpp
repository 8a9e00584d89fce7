#pragma once
// --series, --segment and --label: which part of a volume input a command reads (a DICOM folder's
// series, a Slicer segmentation's segment, a label map's label). Shared by info, convert-volume,
// mesh-from-volume and new.

#include <CLI/CLI.hpp>
#include <string>

#include "calvaria/planning/io/volume_io.hpp"

namespace calvaria::app {

struct VolumeChoice {
  std::string series, segment;
  int label = 0;
  CLI::Option* labelOption = nullptr;

  VolumeReadOptions options() const {
    VolumeReadOptions o;
    o.seriesUid = series;
    o.segment = segment;
    if (labelOption && labelOption->count() > 0) o.label = label;
    return o;
  }
};

inline void addVolumeChoice(CLI::App* command, VolumeChoice& choice) {
  command->add_option("--series", choice.series, "DICOM: the series to read, by SeriesInstanceUID (default: the CT with most slices; `calvaria info DIR` lists them)");
  command->add_option("--segment", choice.segment, "3D Slicer .seg.nrrd: the segment to read, by name");
  choice.labelOption = command->add_option("--label", choice.label, "a label map or .seg.nrrd: the voxels of this label, as a mask");
}

}  // namespace calvaria::app
