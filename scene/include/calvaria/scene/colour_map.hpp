#pragma once
// The colour maps on the CPU side, for the legend: the same control points as shaders/colour_maps.glsl.

#include <glm/glm.hpp>

#include "calvaria/scene/scene.hpp"

namespace calvaria::render {

// Linear RGB of `value` under `colouring` (values beyond the range take the end colours).
glm::vec3 mappedColour(const ScalarColouring& colouring, float value);

}  // namespace calvaria::render
