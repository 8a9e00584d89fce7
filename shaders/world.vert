#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Flat see-through triangles in world coordinates: the squares that show cutting planes.
#include "views.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inColour;

layout(location = 0) out vec4 colour;

void main() {
  gl_Position = views.viewProjection[gl_ViewIndex] * vec4(inPosition, 1.0);
  colour = inColour;
}
