#pragma once
// The Scene's overlays turned into what the overlay pass draws, on the CPU: wide-line segments (the
// polylines, points, plane outlines and the gizmo), see-through triangles (the plane squares) and
// flat triangles in pixels (labels and the legend). Kept apart from the GPU so it is tested alone.

#include <glm/glm.hpp>
#include <vector>

#include "calvaria/scene/scene.hpp"

namespace calvaria::render {

struct LineSegment {
  glm::vec3 from, to;  // equal: a square point
  glm::vec4 colour;    // linear RGB, opacity
  float width;         // pixels
};

struct WorldVertex {
  glm::vec3 position;
  glm::vec4 colour;
};

// A flat triangle's corner in pixels. With anchor.w = 1 the pixel is an offset from where the world
// point anchor.xyz falls in each view (a label, placed per eye with multiview, left out by a view
// that has the anchor behind it); with anchor.w = 0 it is from the top-left corner (the legend).
struct ScreenVertex {
  glm::vec2 pixel;  // y down
  glm::vec4 colour;
  glm::vec4 anchor;
};

struct OverlayGeometry {
  std::vector<LineSegment> lines;        // hidden by the meshes in front of them
  std::vector<LineSegment> linesOnTop;   // drawn over everything
  std::vector<WorldVertex> planeTriangles;
  std::vector<ScreenVertex> screenTriangles;
};

// `width` and `height` are the picture's size in pixels.
OverlayGeometry overlayGeometry(const Scene& scene, int width, int height);

}  // namespace calvaria::render
