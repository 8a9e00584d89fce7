#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Flat triangles in pixel coordinates (x right, y down): text labels and the colour legend, drawn over
// the 3D picture. A label's corners are offsets from where its world anchor falls in this view, so
// that with multiview each eye places it; a view with the anchor behind it leaves the label out.
#include "views.glsl"

layout(location = 0) in vec2 inPixel;
layout(location = 1) in vec4 inColour;
layout(location = 2) in vec4 inAnchor;  // w = 1: a world point the pixels are offsets from

layout(location = 0) out vec4 colour;

void main() {
  vec2 pixel = inPixel;
  colour = inColour;
  if (inAnchor.w > 0.5) {
    const vec4 clip = views.viewProjection[gl_ViewIndex] * vec4(inAnchor.xyz, 1.0);
    if (clip.w <= 0.0) {  // behind the eye: outside the picture
      gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
      return;
    }
    const vec2 anchorNdc = clip.xy / clip.w;
    pixel += vec2((0.5 * anchorNdc.x + 0.5) * views.viewport.x, (0.5 - 0.5 * anchorNdc.y) * views.viewport.y);
  }
  const vec2 ndc = pixel / views.viewport.xy * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);  // the viewport is flipped: +y is up in clip space
}
