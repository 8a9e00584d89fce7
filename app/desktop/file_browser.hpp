#pragma once
// File ▸ Open's window: a folder's subfolders and the files the viewer opens (plans, meshes, scans),
// a path that can be typed, and "Open this folder" for a DICOM series' folder. Dear ImGui has no
// file dialog of its own, and the viewer must not depend on a desktop's.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace calvaria::app {

struct FileBrowserState {
  bool shown = false;
  std::filesystem::path folder;  // the folder listed (the working folder at first)
  std::string path;              // typed, or the entry picked
  // The folder's entries, read when it changes: folders first (name ending in /), then the files.
  std::vector<std::string> entries;
  std::filesystem::path listed;
  std::string problem;           // why the folder cannot be listed
};

// The entries of `folder` that File ▸ Open shows, sorted: subfolders (with a trailing '/'), then plans,
// meshes and scans by name; hidden ones left out.
std::vector<std::string> openableEntries(const std::filesystem::path& folder);

// Between ImGui::NewFrame() and ImGui::Render(), while `state.shown`: the paths to open once the user
// chooses (a double-click, Open, or Open this folder), else nothing.
std::optional<std::vector<std::string>> drawFileBrowser(FileBrowserState& state);

}  // namespace calvaria::app
