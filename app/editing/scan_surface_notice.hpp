#pragma once
// Before a plan made from a scan opens for editing: its surface is meshed first (as `calvaria run`
// makes it), which takes seconds on a large CT; the user is told what the wait is.

#include <cstdio>
#include <filesystem>

#include "calvaria/interaction/editing_session.hpp"

namespace calvaria::app {

inline void announceScanSurface(const std::filesystem::path& planFile, const Plan& plan) {
  if (const MeshFromVolumeProduct* surface = interaction::scanSurfaceOf(plan)) {
    std::printf("%s: meshing the scan '%s' for the surface '%s' it is planned on\n", planFile.string().c_str(), surface->input.c_str(),
                surface->id.c_str());
    std::fflush(stdout);
  }
}

}  // namespace calvaria::app
