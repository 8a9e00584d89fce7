#include "slice_views.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/interaction/slice_scene.hpp"

namespace calvaria::app {
namespace {

constexpr const char* kViewNames[3] = {"axial", "coronal", "sagittal"};

std::vector<double> curveKey(const SlicePlane& plane, const render::Scene& scene) {
  std::vector<double> key{plane.centre.x(), plane.centre.y(), plane.centre.z(), plane.normal().x(), plane.normal().y(), plane.normal().z()};
  for (const render::SceneMesh& object : scene.meshes) {
    key.push_back(double(reinterpret_cast<std::uintptr_t>(object.mesh.get())));
    key.push_back(object.mesh ? double(object.mesh->revision) : 0.0);
    key.push_back(object.visible ? 1.0 : 0.0);
    for (int column = 0; column < 4; ++column)
      for (int row = 0; row < 3; ++row) key.push_back(object.transform[column][row]);
  }
  return key;
}

const std::vector<render::Polyline>& sectionCurves(SectionCurveCache& cache, const SlicePlane& plane, const render::Scene& scene) {
  std::vector<double> key = curveKey(plane, scene);
  if (key != cache.key) {
    cache.curves = interaction::sliceSectionCurves(scene, plane);
    cache.key = std::move(key);
  }
  return cache.curves;
}

ImU32 imguiColour(const glm::vec3& colour, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(colour.x, colour.y, colour.z, alpha)); }

// One view's picture area: its curves, crosshair, edge letters and title, and its mouse.
void drawView(CtSlices& ct, SectionCurveCache& curves, int a, const render::Scene& scene, const ImVec2& size) {
  const SlicePlane plane = ctSlice(ct, a);
  ImGui::PushID(a);
  ImGui::InvisibleButton("view", size);
  const ImVec2 low = ImGui::GetItemRectMin(), high = ImGui::GetItemRectMax();
  const glm::vec4 rectangle(low.x, low.y, high.x, high.y);
  ct.onScreen[a] = rectangle;
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
    const double step = sliceStep(ct.grid, kSliceAxes[a]) * (io.KeyShift ? 10.0 : 1.0);
    moveSlice(ct, a, ct.position[a] + io.MouseWheel * step);
  }
  if (ImGui::IsItemActive())
    moveSlicesTo(ct, interaction::pointOfPixel(plane, rectangle, glm::vec2(io.MousePos.x, io.MousePos.y)), a);

  ImDrawList& draw = *ImGui::GetWindowDrawList();
  draw.PushClipRect(low, high, true);
  for (const render::Polyline& curve : sectionCurves(curves, plane, scene)) {
    std::vector<ImVec2> pixels;
    pixels.reserve(curve.points.size());
    for (const glm::vec3& p : curve.points) {
      const glm::vec2 pixel = interaction::pixelOfPoint(plane, rectangle, interaction::toEigen(p));
      pixels.emplace_back(pixel.x, pixel.y);
    }
    draw.AddPolyline(pixels.data(), int(pixels.size()), imguiColour(curve.colour), curve.closed ? ImDrawFlags_Closed : 0, 1.5f);
  }
  // The crosshair: the other two slices' lines through the point where all three cross.
  const glm::vec2 cross = interaction::pixelOfPoint(plane, rectangle, crosshairPoint(ct));
  const ImU32 crosshairColour = imguiColour({0.25f, 0.9f, 0.35f}, 0.8f);
  draw.AddLine(ImVec2(low.x, cross.y), ImVec2(high.x, cross.y), crosshairColour, 1.0f);
  draw.AddLine(ImVec2(cross.x, low.y), ImVec2(cross.x, high.y), crosshairColour, 1.0f);
  // The view's name and position at the top-left, on a dark box so that it reads over bone; the
  // patient's directions on the edges (the top one below the name where they would meet).
  const ImU32 white = imguiColour({1.0f, 1.0f, 1.0f});
  char title[64];
  const char axisLetter[3] = {'S', 'P', 'L'};
  std::snprintf(title, sizeof title, "%s %c %.1f mm", kViewNames[a], axisLetter[a], double(ct.position[a]));
  const ImVec2 titleSize = ImGui::CalcTextSize(title);
  draw.AddRectFilled(low, ImVec2(low.x + titleSize.x + 6.0f, low.y + titleSize.y + 4.0f), imguiColour({0.0f, 0.0f, 0.0f}, 0.6f));
  draw.AddText(ImVec2(low.x + 3.0f, low.y + 2.0f), white, title);
  const char right[2] = {interaction::patientDirectionLetter(plane.right), 0}, left[2] = {interaction::patientDirectionLetter(-plane.right), 0};
  const char down[2] = {interaction::patientDirectionLetter(plane.down), 0}, up[2] = {interaction::patientDirectionLetter(-plane.down), 0};
  const float middleX = 0.5f * (low.x + high.x), middleY = 0.5f * (low.y + high.y), line = ImGui::GetTextLineHeight();
  const float upX = middleX - 0.5f * ImGui::CalcTextSize(up).x;
  const float upY = upX < low.x + titleSize.x + 10.0f ? low.y + titleSize.y + 6.0f : low.y + 2.0f;
  draw.AddText(ImVec2(low.x + 3.0f, middleY - 0.5f * line), white, left);
  draw.AddText(ImVec2(high.x - 3.0f - ImGui::CalcTextSize(right).x, middleY - 0.5f * line), white, right);
  draw.AddText(ImVec2(upX, upY), white, up);
  draw.AddText(ImVec2(middleX - 0.5f * ImGui::CalcTextSize(down).x, high.y - line - 2.0f), white, down);
  draw.PopClipRect();
  ImGui::PopID();
}

}  // namespace

void drawSliceViews(CtSlices& ct, SliceViews& views, const render::Scene& scene, float pixelsWide, float pixelsHigh) {
  ct.onScreen = {};
  // Three pictures side by side, each as large as a third of the picture's width allows (and no more
  // than a third of its height), in the proportions of the volume's extent on its plane.
  const float side = std::clamp(std::min((pixelsWide - 60.0f) / 3.0f, pixelsHigh / 3.0f), 80.0f, 420.0f);
  ImVec2 sizes[3];
  float tallest = 0.0f;
  for (int a = 0; a < 3; ++a) {
    const SlicePlane plane = ctSlice(ct, a);
    const float aspect = float(plane.halfWidthMm / plane.halfHeightMm);
    sizes[a] = aspect >= 1.0f ? ImVec2(side, side / aspect) : ImVec2(side * aspect, side);
    tallest = std::max(tallest, sizes[a].y);
  }
  // Above the status bar, at the bottom left.
  ImGui::SetNextWindowPos(ImVec2(10.0f, pixelsHigh - 34.0f), ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
  // No background: the pictures are drawn by the renderer under the panels, and must show through.
  ImGui::Begin("CT views", &views.shown, ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoScrollbar);
  for (int a = 0; a < 3; ++a) {
    if (a > 0) ImGui::SameLine();
    drawView(ct, views.curves[a], a, scene, sizes[a]);
  }
  ImGui::End();
}

}  // namespace calvaria::app
