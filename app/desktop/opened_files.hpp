#pragma once
// What File ▸ Open or files dropped on the viewer's window ask it to show: a plan to edit, meshes to
// look at, and a scan (a DICOM folder, DICOMDIR or volume file) for the CT slices, alone or under
// the meshes.

#include <string>
#include <vector>

namespace calvaria::app {

struct OpenRequest {
  std::string plan;                 // a plan, alone
  std::vector<std::string> meshes;  // .stl, .obj, .ply
  std::string scan;                 // at most one
};

// Sorts `paths` by kind. Throws Error naming the path at fault: one that is not there, of no kind the
// viewer opens, a plan with other files, two plans or two scans.
OpenRequest classifyOpened(const std::vector<std::string>& paths);

}  // namespace calvaria::app
