#include "calvaria/scene/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace calvaria::render {
namespace {

// sRGB control points; shaders/colour_maps.glsl has the same (change both together).
constexpr std::array<glm::vec3, 9> kViridis{{{0.267004f, 0.004874f, 0.329415f}, {0.278826f, 0.175490f, 0.483397f},
                                              {0.229739f, 0.322361f, 0.545706f}, {0.172719f, 0.448791f, 0.557885f},
                                              {0.127568f, 0.566949f, 0.550556f}, {0.157851f, 0.683765f, 0.501686f},
                                              {0.369214f, 0.788888f, 0.382914f}, {0.678489f, 0.863742f, 0.189503f},
                                              {0.993248f, 0.906157f, 0.143936f}}};
constexpr std::array<glm::vec3, 9> kDiverging{{{0.129f, 0.400f, 0.675f}, {0.263f, 0.576f, 0.765f}, {0.573f, 0.773f, 0.871f},
                                                {0.820f, 0.898f, 0.941f}, {0.969f, 0.969f, 0.969f}, {0.992f, 0.859f, 0.780f},
                                                {0.957f, 0.647f, 0.510f}, {0.839f, 0.376f, 0.302f}, {0.698f, 0.094f, 0.169f}}};

float linearFromSrgb(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

}  // namespace

glm::vec3 mappedColour(const ScalarColouring& colouring, float value) {
  const float span = std::max(colouring.max - colouring.min, 1e-12f);
  const float t = std::clamp((value - colouring.min) / span, 0.0f, 1.0f) * 8.0f;
  const int i = std::min(static_cast<int>(std::floor(t)), 7);
  const auto& table = colouring.map == ColourMap::Viridis ? kViridis : kDiverging;
  const glm::vec3 srgb = glm::mix(table[i], table[i + 1], t - float(i));
  return {linearFromSrgb(srgb.r), linearFromSrgb(srgb.g), linearFromSrgb(srgb.b)};
}

}  // namespace calvaria::render
