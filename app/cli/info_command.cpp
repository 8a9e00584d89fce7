#include <fmt/format.h>

#include <cstdio>

#include "calvaria/planning/io/dicom_series.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "commands.hpp"
#include "mesh_summary.hpp"
#include "volume_choice.hpp"

namespace calvaria::app {
namespace {

// Every series of a DICOM folder, the one read by default marked, so that --series is easy to give.
std::string describeDicomFolder(const DicomFolder& folder, const DicomSeries& chosen) {
  std::string text = fmt::format("  DICOM series     {}", folder.series.size());
  if (folder.otherFiles) text += fmt::format(" ({} other files ignored)", folder.otherFiles);
  text += "\n";
  for (const DicomSeries& s : folder.series)
    text += fmt::format("  {} {}  {:<3} {:>4} slices of {} x {}  \"{}\"\n", &s == &chosen ? '*' : ' ', s.uid, s.modality,
                        s.files.size(), s.columns, s.rows, s.description);
  text += fmt::format("  reading          {} (--series UID for another)\n", chosen.uid);
  return text;
}

std::string describeSegments(const std::vector<SegmentationSegment>& segments) {
  std::string text = fmt::format("  segments         {}\n", segments.size());
  for (const SegmentationSegment& s : segments)
    text += fmt::format("    '{}'  label {}{}\n", s.name, s.label, s.layer ? fmt::format(", layer {}", s.layer) : "");
  return text;
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto* command = app.add_subcommand("info", "Describe a mesh (STL, OBJ, PLY) or a volume (DICOM, NIfTI, NRRD, MetaImage)");
  command->footer(
      "For a mesh: triangles, vertices, connected components, whether it is watertight, boundary loops,\n"
      "non-manifold and mis-oriented edges, degenerate faces, bounding box in mm, area and enclosed volume.\n"
      "STL corners are welded where bit-identical, so counts describe the surface, not the triangle soup.\n"
      "For a DICOM folder: every series in it (UID, modality, slices, size, description), then the one read.\n"
      "For a 3D Slicer .seg.nrrd: its segments.");
  static std::string file;
  static VolumeChoice choice;
  command->add_option("FILE", file, "mesh or volume file, or a DICOM folder")->required();
  addVolumeChoice(command, choice);
  command->callback([] {
    if (isVolumePath(file)) {
      const VolumeReadOptions options = choice.options();
      if (isDicomPath(file) && !options.label) {  // (readVolume below refuses a label for a series)
        // The folder is scanned once: for its list of series, and for the one read from it.
        const DicomFolder folder = scanDicomFolder(file);
        const DicomSeries* chosen = &defaultDicomSeries(folder, file);
        for (const DicomSeries& s : folder.series)
          if (s.uid == options.seriesUid) chosen = &s;
        const Volume volume = readDicomSeries(*chosen);
        std::printf("%s\n%s%s", file.c_str(), describeDicomFolder(folder, *chosen).c_str(), describeVolume(volume).c_str());
        return;
      }
      std::string header;
      if (isSegmentationPath(file)) {
        const auto segments = segmentationSegments(file);
        header = describeSegments(segments);
        if (options.segment.empty() && !options.label && segments.size() > 1) {
          std::printf("%s\n%s", file.c_str(), header.c_str());  // no one segment to describe
          return;
        }
      }
      const Volume volume = readVolume(file, options);
      std::printf("%s\n%s%s", file.c_str(), header.c_str(), describeVolume(volume).c_str());
      return;
    }
    const TriMesh mesh = readMesh(file);
    std::printf("%s\n%s", file.c_str(), describeMesh(meshStatistics(mesh)).c_str());
  });
}

}  // namespace calvaria::app
