// The overlays as the CPU lays them out, before any GPU: segments, plane squares, labels beside their
// anchors (each view places them), the legend's bands in the map's colours.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "calvaria/scene/colour_map.hpp"
#include "calvaria/renderer/overlay_geometry.hpp"

namespace calvaria::render {
namespace {

TEST(OverlayGeometry, PolylinesPointsAndPlanesBecomeSegmentsAndTriangles) {
  Scene scene;
  scene.polylines.push_back({{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}}, true});
  scene.polylines.push_back({{{0, 0, 0}, {0, 0, 5}}, false, {1, 1, 1}, 2.0f, true});
  scene.points.push_back({{{1, 2, 3}}, {1, 1, 1}, 6.0f});
  scene.planes.push_back({{0, 0, 0}, {0, 0, 1}, 20.0f});
  const OverlayGeometry geometry = overlayGeometry(scene, 320, 240);
  // 3 segments of the closed triangle, 1 point, 4 plane outline edges; 1 segment on top.
  EXPECT_EQ(geometry.lines.size(), 3u + 1u + 4u);
  EXPECT_EQ(geometry.linesOnTop.size(), 1u);
  EXPECT_EQ(geometry.lines[3].from, geometry.lines[3].to);  // the point
  ASSERT_EQ(geometry.planeTriangles.size(), 6u);
  for (const WorldVertex& v : geometry.planeTriangles) {
    EXPECT_NEAR(v.position.z, 0.0f, 1e-6f);
    EXPECT_NEAR(std::max(std::abs(v.position.x), std::abs(v.position.y)), 10.0f, 1e-4f);  // a 20 mm square
  }
}

TEST(OverlayGeometry, LabelsAreLaidOutBesideTheirAnchorsForEachViewToPlace) {
  Scene scene;
  scene.labels.push_back({{0, 0, 0}, "12.5 mm"});
  scene.legend = Legend{{ColourMap::Viridis, 0.0f, 4.0f}, ""};
  const OverlayGeometry geometry = overlayGeometry(scene, 320, 240);
  glm::vec2 low(1e9f), high(-1e9f);
  std::size_t anchored = 0;
  for (const ScreenVertex& v : geometry.screenTriangles) {
    if (v.anchor.w == 0.0f) continue;  // the legend: pixels of the picture
    ++anchored;
    EXPECT_EQ(v.anchor, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    low = glm::min(low, v.pixel), high = glm::max(high, v.pixel);
  }
  ASSERT_GT(anchored, 6u);  // the box and the letters
  // The label's box starts just right of its anchor and above it (pixels, y down).
  EXPECT_NEAR(low.x, 6.0f, 1e-4f);
  EXPECT_GT(high.x, 6.0f + 50.0f);  // seven letters at 2x
  EXPECT_LT(high.y, 0.0f);
}

TEST(OverlayGeometry, LegendBandsTakeTheMapsColours) {
  Scene scene;
  scene.legend = Legend{{ColourMap::Viridis, 0.0f, 4.0f}, ""};
  const OverlayGeometry geometry = overlayGeometry(scene, 320, 240);
  // The first band's top edge is the maximum, the last band's bottom the minimum.
  ASSERT_GE(geometry.screenTriangles.size(), 32u * 6u);
  EXPECT_EQ(glm::vec3(geometry.screenTriangles.front().colour), mappedColour(scene.legend->colouring, 4.0f));
  EXPECT_EQ(glm::vec3(geometry.screenTriangles[31 * 6 + 2].colour), mappedColour(scene.legend->colouring, 0.0f));
}

TEST(ColourMap, EndsAndMiddleAreTheMapsOwn) {
  // Viridis from dark purple to yellow; the diverging map white in the middle. Linear RGB.
  const glm::vec3 purple = mappedColour({ColourMap::Viridis, 0.0f, 1.0f}, -5.0f);  // clamped to the low end
  const glm::vec3 yellow = mappedColour({ColourMap::Viridis, 0.0f, 1.0f}, 1.0f);
  EXPECT_GT(purple.b, purple.g);
  EXPECT_GT(yellow.r, 0.9f);
  EXPECT_GT(yellow.g, 0.75f);
  const glm::vec3 white = mappedColour({ColourMap::Diverging, -2.0f, 2.0f}, 0.0f);
  EXPECT_NEAR(white.r, white.b, 1e-6f);
  EXPECT_GT(white.g, 0.9f);
  EXPECT_GT(mappedColour({ColourMap::Diverging, -2.0f, 2.0f}, 2.0f).r, 0.4f);
  EXPECT_GT(mappedColour({ColourMap::Diverging, -2.0f, 2.0f}, -2.0f).b, 0.4f);
}

}  // namespace
}  // namespace calvaria::render
