#include "file_browser.hpp"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "calvaria/planning/io/volume_io.hpp"

namespace calvaria::app {
namespace {

bool openableFile(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* ending : {".json", ".stl", ".obj", ".ply", ".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".nii.gz", ".dcm", ".ima"})
    if (name.size() > std::strlen(ending) && name.ends_with(ending)) return true;
  return name == "dicomdir";
}

}  // namespace

std::vector<std::string> openableEntries(const std::filesystem::path& folder) {
  std::vector<std::string> folders, files;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ignored;
    if (entry.is_directory(ignored)) folders.push_back(name + "/");
    else if (openableFile(entry.path())) files.push_back(name);
  }
  std::sort(folders.begin(), folders.end());
  std::sort(files.begin(), files.end());
  folders.insert(folders.end(), files.begin(), files.end());
  return folders;
}

std::optional<std::vector<std::string>> drawFileBrowser(FileBrowserState& state) {
  if (state.folder.empty()) state.folder = std::filesystem::current_path();
  if (state.listed != state.folder) {
    state.listed = state.folder;
    state.problem.clear();
    try {
      state.entries = openableEntries(state.folder);
    } catch (const std::filesystem::filesystem_error& e) {
      state.entries.clear();
      state.problem = e.code().message();
    }
  }
  std::optional<std::vector<std::string>> chosen;
  const ImGuiViewport& screen = *ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(screen.Size.x * 0.5f, screen.Size.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(520.0f, 420.0f), ImGuiCond_Appearing);
  ImGui::Begin("Open a plan, meshes or a scan", &state.shown, ImGuiWindowFlags_NoCollapse);
  ImGui::TextWrapped("%s", state.folder.string().c_str());
  if (ImGui::Button("up") && state.folder.has_parent_path()) state.folder = state.folder.parent_path();
  ImGui::SameLine();
  if (ImGui::Button("Open this folder (a DICOM series)")) chosen = std::vector<std::string>{state.folder.string()};
  if (!state.problem.empty()) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1.0f), "cannot list it: %s", state.problem.c_str());
  ImGui::BeginChild("entries", ImVec2(0.0f, -2.0f * ImGui::GetFrameHeightWithSpacing()), true);
  for (const std::string& entry : state.entries) {
    const bool isFolder = entry.back() == '/';
    const std::filesystem::path full = state.folder / (isFolder ? entry.substr(0, entry.size() - 1) : entry);
    if (ImGui::Selectable(entry.c_str(), state.path == full.string(), ImGuiSelectableFlags_AllowDoubleClick)) {
      state.path = full.string();
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (isFolder) state.folder = full, state.path.clear();
        else chosen = std::vector<std::string>{full.string()};
      }
    }
  }
  ImGui::EndChild();
  char typed[1024] = {};
  std::strncpy(typed, state.path.c_str(), sizeof typed - 1);
  ImGui::SetNextItemWidth(-80.0f);
  if (ImGui::InputText("##path", typed, sizeof typed)) state.path = typed;
  ImGui::SameLine();
  if (ImGui::Button("Open", ImVec2(70.0f, 0.0f)) && !state.path.empty()) chosen = std::vector<std::string>{state.path};
  ImGui::End();
  if (chosen) state.shown = false;
  return chosen;
}

}  // namespace calvaria::app
