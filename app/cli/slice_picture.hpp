#pragma once
// `calvaria render … --slice`: one CT slice with every mesh's section curve on it, for reports.

#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/volume/volume.hpp"
#include "calvaria/planning/volume/volume_slice.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::app {

// The volume the slice samples: `ct` when given, else the first volume input of the first plan among
// `inputs`; none when neither is there. sliceVolume throws Error instead.
std::optional<Volume> ctOfInputs(const std::vector<std::string>& inputs, const std::string& ct);
Volume sliceVolume(const std::vector<std::string>& inputs, const std::string& ct);

// "axial:Z", "coronal:Y", "sagittal:X" (mm, LPS; without ":" the middle slice), or "plane:ID", the
// plan's cutting plane ID. Throws Error naming the option otherwise.
SlicePlane parseSlice(const std::string& spec, const Volume& volume, const std::vector<std::string>& inputs);

// "bone", "soft-tissue", "brain", "mask", or "CENTRE,WIDTH"; empty: the volume's default.
DisplayWindow parseWindow(const std::string& text, const Volume& volume);

// The slice, with the section curves of `meshes`' meshes (which are not drawn themselves).
// With `threshold`, the voxels above it tinted (the bone threshold previewed).
render::Scene sliceScene(const render::Scene& meshes, const Volume& volume, const SlicePlane& plane, const DisplayWindow& window,
                         std::optional<double> threshold = std::nullopt);

}  // namespace calvaria::app
