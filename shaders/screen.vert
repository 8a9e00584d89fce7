#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Flat triangles in pixel coordinates (x right, y down from the top-left corner): text labels and the
// colour legend, drawn over the 3D picture.
#include "views.glsl"

layout(location = 0) in vec2 inPixel;
layout(location = 1) in vec4 inColour;

layout(location = 0) out vec4 colour;

void main() {
  const vec2 ndc = inPixel / views.viewport.xy * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);  // the viewport is flipped: +y is up in clip space
  colour = inColour;
}
