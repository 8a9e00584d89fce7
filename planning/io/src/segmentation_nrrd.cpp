// 3D Slicer's segmentation files (.seg.nrrd): a label map NRRD whose key/value pairs name the segments
// ("Segment0_Name:=Skull", "Segment0_LabelValue:=1", "Segment0_Layer:=0"). Overlapping segments are
// kept in layers: a 4D NRRD whose first axis lists them.

#include <teem/nrrd.h>

#include <algorithm>
#include <charconv>
#include <optional>
#include <cstdlib>
#include <cstring>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "nrrd_detail.hpp"

namespace calvaria {
namespace {

std::optional<std::string> keyValue(const Nrrd& nrrd, const std::string& key) {
  char* value = nrrdKeyValueGet(&nrrd, key.c_str());
  if (!value) return std::nullopt;
  std::string text(value);
  std::free(value);
  return text;
}

std::optional<int> wholeNumber(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  int x = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), x);
  if (ec != std::errc() || end != text->data() + text->size()) return std::nullopt;
  return x;
}

std::vector<SegmentationSegment> segmentsOf(const Nrrd& nrrd) {
  std::vector<SegmentationSegment> segments;
  for (int i = 0;; ++i) {
    const std::string prefix = "Segment" + std::to_string(i) + "_";
    const auto name = keyValue(nrrd, prefix + "Name");
    if (!name) break;
    SegmentationSegment s;
    s.name = *name;
    s.label = wholeNumber(keyValue(nrrd, prefix + "LabelValue")).value_or(i + 1);  // files before layers: 1, 2, ...
    s.layer = wholeNumber(keyValue(nrrd, prefix + "Layer")).value_or(0);
    segments.push_back(s);
  }
  return segments;
}

std::string listed(const std::vector<SegmentationSegment>& segments) {
  std::string text;
  for (const SegmentationSegment& s : segments)
    text += (text.empty() ? "" : ", ") + ("'" + s.name + "' (label " + std::to_string(s.label) +
                                          (s.layer ? ", layer " + std::to_string(s.layer) : std::string()) + ")");
  return text.empty() ? "none" : text;
}

}  // namespace

bool isSegmentationPath(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name.ends_with(".seg.nrrd");
}

std::vector<SegmentationSegment> segmentationSegments(const std::filesystem::path& path) {
  return segmentsOf(*detail::loadNrrd(path));
}

Volume readSegmentation(const std::filesystem::path& path, const VolumeReadOptions& options) {
  const detail::NrrdPointer nrrd = detail::loadNrrd(path);
  if (nrrd->dim != 3 && nrrd->dim != 4)
    throw FileError(path, "expected a 3D label map or 4D layers, the NRRD has " + std::to_string(nrrd->dim) + " axes");
  const int layers = nrrd->dim == 4 ? static_cast<int>(nrrd->axis[0].size) : 1;
  const std::vector<SegmentationSegment> segments = segmentsOf(*nrrd);

  SegmentationSegment chosen;
  if (!options.segment.empty()) {
    const auto it = std::find_if(segments.begin(), segments.end(), [&](const auto& s) { return s.name == options.segment; });
    if (it == segments.end())
      throw FileError(path, "no segment named '" + options.segment + "' (its segments: " + listed(segments) + ")");
    chosen = *it;
  } else if (options.label) {
    chosen.label = *options.label;
    chosen.layer = 0;
    for (const SegmentationSegment& s : segments)
      if (s.label == *options.label) chosen = s;
  } else if (segments.size() == 1) {
    chosen = segments.front();
  } else {
    throw FileError(path, std::to_string(segments.size()) + " segments (" + listed(segments) +
                              "): choose one with --segment NAME or --label N");
  }
  if (chosen.layer < 0 || chosen.layer >= layers)
    throw FileError(path, "segment '" + chosen.name + "' is in layer " + std::to_string(chosen.layer) + " of " + std::to_string(layers));

  Volume labels = detail::nrrdGrid(*nrrd, nrrd->dim == 4 ? 1 : 0, path);
  const std::size_t width = bytesPerVoxel(labels.type);
  const std::size_t count = labels.voxelCount();
  labels.data.resize(count * width * static_cast<std::size_t>(layers));
  std::memcpy(labels.data.data(), nrrd->data, labels.data.size());

  // The chosen layer's label as 1, the rest as 0. Volume::value reads voxel v of a one-layer grid, so
  // index the layered data as a grid `layers` times longer.
  Volume mask = labels;
  mask.type = ScalarType::UInt8;
  mask.data.assign(count, std::byte{0});
  std::size_t inside = 0;
  for (std::size_t v = 0; v < count; ++v) {
    if (labels.value(v * static_cast<std::size_t>(layers) + static_cast<std::size_t>(chosen.layer)) == chosen.label) {
      mask.data[v] = std::byte{1};
      ++inside;
    }
  }
  if (inside == 0)
    throw FileError(path, "no voxel has label " + std::to_string(chosen.label) + " (its segments: " + listed(segments) + ")");
  validateVolume(mask, path.string());
  return mask;
}

}  // namespace calvaria
