#include "viewer_panel.hpp"

#include <imgui.h>

#include <array>


namespace calvaria::app {

namespace {

void drawCtSlices(CtSlices& ct, SliceViews& views) {
  ImGui::Separator();
  ImGui::TextUnformatted("CT slices");
  ImGui::SameLine();
  ImGui::Checkbox("2D views", &views.shown);
  constexpr std::array<const char*, 3> names{"axial (S)", "coronal (P)", "sagittal (L)"};
  for (int a = 0; a < 3; ++a) {
    ImGui::PushID(a);
    ImGui::Checkbox("##shown", &ct.shown[a]);
    ImGui::SameLine();
    const auto [low, high] = sliceRange(ct.grid, kSliceAxes[a]);
    ImGui::SetNextItemWidth(200);
    ImGui::SliderFloat(names[a], &ct.position[a], float(low), float(high), "%.1f mm");
    ImGui::PopID();
  }
  ImGui::SetNextItemWidth(140);
  int preset = ct.preset;
  if (ImGui::Combo("window", &preset, kWindowPresetNames, int(std::size(kWindowPresetNames)))) setWindowPreset(ct, preset);
  float level = float(ct.window.centre), width = float(ct.window.width);
  ImGui::SetNextItemWidth(90);
  const bool a = ImGui::DragFloat("L", &level, 5.0f);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  const bool b = ImGui::DragFloat("W", &width, 5.0f, 1.0f, 1e5f);
  if (a || b) ct.window = {level, std::max(width, 1.0f), "custom"}, ct.preset = 4;
  ImGui::Checkbox("bone above", &ct.previewThreshold);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  ImGui::DragFloat("##threshold", &ct.threshold, 5.0f, -1024.0f, 4000.0f, "%.0f");
}

}  // namespace

void drawViewerPanel(render::Scene& scene, render::OrbitCamera& camera, const render::Bounds& bounds, float aspect,
                     ViewerPanelState& state) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Calvaria", nullptr, ImGuiWindowFlags_MenuBar);
  if (ImGui::BeginMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Open...")) state.browser.shown = true;
      ImGui::EndMenu();
    }
    ImGui::EndMenuBar();
  }
  if (!state.notice.empty()) ImGui::TextWrapped("%s", state.notice.c_str());
  ImGui::TextUnformatted("View");
  constexpr std::array<const char*, 6> names{"Anterior", "Posterior", "Left", "Right", "Superior", "Inferior"};
  for (int k = 0; k < 6; ++k) {
    if (k % 3) ImGui::SameLine();
    if (ImGui::Button(names[k], ImVec2(85, 0))) {
      camera.setView(static_cast<render::AnatomicalView>(k));
      camera.fitTo(bounds, aspect);
    }
  }
  bool orthographic = camera.orthographic();
  if (ImGui::Checkbox("orthographic", &orthographic)) camera.setOrthographic(orthographic);
  ImGui::SameLine();
  if (ImGui::Button("fit")) camera.fitTo(bounds, aspect);

  ImGui::Separator();
  ImGui::TextUnformatted("Objects");
  for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
    render::SceneMesh& object = scene.meshes[k];
    ImGui::PushID(static_cast<int>(k));
    ImGui::Checkbox("##visible", &object.visible);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    ImGui::SliderFloat("##opacity", &object.opacity, 0.05f, 1.0f, "%.2f");
    ImGui::SameLine();
    ImGui::ColorEdit3("##colour", &object.colour.x, ImGuiColorEditFlags_NoInputs);  // for this view; a segment's is kept in the plan
    ImGui::SameLine();
    ImGui::TextUnformatted(object.name.c_str());
    ImGui::PopID();
  }

  ImGui::Separator();
  ImGui::Checkbox("section", &state.section);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  ImGui::Combo("##axis", &state.sectionAxis, "left-right\0front-back\0up-down\0");
  const int axis = state.sectionAxis;
  const float half = 0.5f * (bounds.max[axis] - bounds.min[axis]);
  ImGui::SliderFloat("offset (mm)", &state.sectionOffset, -half, half, "%.1f");
  if (state.section) {
    render::SectionPlane plane;
    plane.normal = glm::vec3(0.0f);
    plane.normal[axis] = 1.0f;
    plane.point = bounds.centre();
    plane.point[axis] += state.sectionOffset;
    scene.section = plane;
  } else {
    scene.section.reset();
  }
  if (state.ct) drawCtSlices(*state.ct, state.views);
  ImGui::Separator();
  ImGui::Text("%.1f ms a frame", state.frameMilliseconds);
  ImGui::End();
}

}  // namespace calvaria::app
