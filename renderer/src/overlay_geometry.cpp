#include "calvaria/renderer/overlay_geometry.hpp"

#include <stb/stb_easy_font.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "calvaria/scene/colour_map.hpp"

namespace calvaria::render {
namespace {

constexpr float kTextScale = 2.0f;  // stb_easy_font letters are 7 pixels high; twice that reads at a glance

void addPolyline(std::vector<LineSegment>& out, const std::vector<glm::vec3>& points, bool closed, const glm::vec4& colour, float width) {
  for (std::size_t k = 0; k + 1 < points.size(); ++k) out.push_back({points[k], points[k + 1], colour, width});
  if (closed && points.size() > 2) out.push_back({points.back(), points.front(), colour, width});
}

// Two unit vectors that with `normal` make a right-handed frame.
std::pair<glm::vec3, glm::vec3> planeAxes(const glm::vec3& normal) {
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 helper = std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 u = glm::normalize(glm::cross(helper, n));
  return {u, glm::cross(n, u)};
}

constexpr glm::vec4 kNoAnchor{0.0f};  // pixels from the picture's top-left corner

void addRectangle(std::vector<ScreenVertex>& out, glm::vec2 low, glm::vec2 high, const glm::vec4& top, const glm::vec4& bottom,
                  const glm::vec4& anchor = kNoAnchor) {
  const ScreenVertex a{low, top, anchor}, b{{high.x, low.y}, top, anchor}, c{high, bottom, anchor}, d{{low.x, high.y}, bottom, anchor};
  out.insert(out.end(), {a, b, c, a, c, d});
}

// The text as stb_easy_font can draw it: it has ASCII only, so a degree sign is written out.
std::string drawable(const std::string& text) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text.compare(k, 2, "\u00b0") == 0) {
      out += " deg";
      ++k;
    } else {
      out += text[k];
    }
  }
  return out;
}

float textWidth(const std::string& text) {
  std::string copy = drawable(text);
  return kTextScale * float(stb_easy_font_width(copy.data()));
}

// Text with its top-left corner at `corner`, on a dark box so that it reads over bone and background.
void addText(std::vector<ScreenVertex>& out, const std::string& text, glm::vec2 corner, const glm::vec3& colour,
             const glm::vec4& anchor = kNoAnchor) {
  const float width = textWidth(text), height = kTextScale * 7.0f, pad = 4.0f;
  const glm::vec4 box(0.0f, 0.0f, 0.0f, 0.55f);
  addRectangle(out, corner - glm::vec2(pad), corner + glm::vec2(width + pad, height + pad), box, box, anchor);
  std::string copy = drawable(text);
  std::vector<char> buffer(copy.size() * 64 * 16 + 64);  // stb_easy_font: at most about 60 quads per letter
  unsigned char unused[4] = {255, 255, 255, 255};
  const int quads = stb_easy_font_print(0.0f, 0.0f, copy.data(), unused, buffer.data(), static_cast<int>(buffer.size()));
  const glm::vec4 ink(colour, 1.0f);
  for (int q = 0; q < quads; ++q) {
    glm::vec2 corners[4];
    for (int k = 0; k < 4; ++k) {
      float xyz[3];
      std::memcpy(xyz, buffer.data() + (q * 4 + k) * 16, sizeof xyz);
      corners[k] = corner + kTextScale * glm::vec2(xyz[0], xyz[1]);
    }
    out.insert(out.end(), {{corners[0], ink, anchor}, {corners[1], ink, anchor}, {corners[2], ink, anchor},
                           {corners[0], ink, anchor}, {corners[2], ink, anchor}, {corners[3], ink, anchor}});
  }
}

std::string number(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", static_cast<double>(value));
  return text;
}

void addLegend(std::vector<ScreenVertex>& out, const Legend& legend, int width, int height) {
  const float right = float(width) - 24.0f, left = right - 22.0f;
  const float top = 0.2f * float(height), bottom = 0.8f * float(height);
  constexpr int bands = 32;
  for (int k = 0; k < bands; ++k) {
    // Band k spans from value t1 (top edge) down to t0 (bottom edge); the top is the range's maximum.
    const float t1 = 1.0f - float(k) / bands, t0 = 1.0f - float(k + 1) / bands;
    const ScalarColouring& c = legend.colouring;
    const glm::vec4 upper(mappedColour(c, c.min + t1 * (c.max - c.min)), 1.0f), lower(mappedColour(c, c.min + t0 * (c.max - c.min)), 1.0f);
    addRectangle(out, {left, top + (bottom - top) * float(k) / bands}, {right, top + (bottom - top) * float(k + 1) / bands}, upper, lower);
  }
  const glm::vec3 white(1.0f);
  const float mid = 0.5f * (legend.colouring.min + legend.colouring.max);
  const float half = kTextScale * 3.5f;
  for (const auto& [value, y] : {std::pair{legend.colouring.max, top}, std::pair{mid, 0.5f * (top + bottom)}, std::pair{legend.colouring.min, bottom}}) {
    const std::string text = number(value);
    addText(out, text, {left - 12.0f - textWidth(text), y - half}, white);
  }
  if (!legend.title.empty()) addText(out, legend.title, {right - textWidth(legend.title), top - 40.0f}, white);
}

}  // namespace

OverlayGeometry overlayGeometry(const Scene& scene, int width, int height) {
  OverlayGeometry geometry;
  for (const Polyline& line : scene.polylines)
    addPolyline(line.onTop ? geometry.linesOnTop : geometry.lines, line.points, line.closed, glm::vec4(line.colour, 1.0f), line.width);
  for (const PointSet& set : scene.points)
    for (const glm::vec3& p : set.points) (set.onTop ? geometry.linesOnTop : geometry.lines).push_back({p, p, glm::vec4(set.colour, 1.0f), set.size});

  for (const PlaneOverlay& plane : scene.planes) {
    const auto [u, v] = planeAxes(plane.normal);
    const float h = 0.5f * plane.size;
    const glm::vec3 corners[4] = {plane.centre - h * u - h * v, plane.centre + h * u - h * v, plane.centre + h * u + h * v,
                                  plane.centre - h * u + h * v};
    const glm::vec4 fill(plane.colour, plane.opacity);
    for (const int k : {0, 1, 2, 0, 2, 3}) geometry.planeTriangles.push_back({corners[k], fill});
    addPolyline(geometry.lines, {corners[0], corners[1], corners[2], corners[3]}, true,
                glm::vec4(glm::min(plane.colour * 1.4f + 0.15f, glm::vec3(1.0f)), 1.0f), 2.5f);
  }

  if (scene.gizmo) {
    const Gizmo& gizmo = *scene.gizmo;
    const glm::vec3 axisColours[3] = {{0.9f, 0.12f, 0.1f}, {0.15f, 0.8f, 0.15f}, {0.15f, 0.35f, 1.0f}};
    for (int k = 0; k < 3; ++k) {
      const bool active = gizmo.activeAxis == k;
      const glm::vec4 colour(active ? glm::vec3(1.0f, 0.9f, 0.2f) : axisColours[k], 1.0f);
      const glm::vec3 axis = glm::normalize(gizmo.axes[k]);
      const glm::vec3 tip = gizmo.origin + gizmo.size * axis;
      geometry.linesOnTop.push_back({gizmo.origin, tip, colour, active ? 5.0f : 3.0f});
      geometry.linesOnTop.push_back({tip, tip, colour, 10.0f});
      if (gizmo.rotate && (gizmo.ringMask & (1u << k)) != 0) {
        const auto [u, v] = planeAxes(axis);
        std::vector<glm::vec3> ring;
        for (int s = 0; s < 64; ++s) {
          const float a = 2.0f * std::numbers::pi_v<float> * float(s) / 64.0f;
          ring.push_back(gizmo.origin + kGizmoRingShare * gizmo.size * (std::cos(a) * u + std::sin(a) * v));
        }
        addPolyline(geometry.linesOnTop, ring, true, colour, active ? 4.0f : 2.0f);
      }
    }
  }

  // Each view places a label beside where its anchor falls (screen.vert), so both eyes read it.
  for (const Label& label : scene.labels)
    addText(geometry.screenTriangles, label.text, glm::vec2(10.0f, -10.0f - kTextScale * 7.0f), label.colour, glm::vec4(label.anchor, 1.0f));
  if (scene.legend) addLegend(geometry.screenTriangles, *scene.legend, width, height);
  return geometry;
}

}  // namespace calvaria::render
