#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Wide lines and points: each segment (one instance) becomes a quad of its width in pixels, with
// square ends half the width long so that the segments of a polyline join; a segment whose two ends
// coincide is a square point.
#include "views.glsl"

layout(location = 0) in vec3 inFrom;         // per instance
layout(location = 1) in vec3 inTo;           // per instance
layout(location = 2) in vec4 inColour;       // per instance, linear RGB and opacity
layout(location = 3) in float inWidth;       // per instance, pixels

layout(location = 0) out vec4 colour;

void main() {
  // Corners of the quad as (along, across): two triangles.
  const vec2 corners[6] = vec2[6](vec2(0, -1), vec2(1, -1), vec2(1, 1), vec2(0, -1), vec2(1, 1), vec2(0, 1));
  const vec2 corner = corners[gl_VertexIndex];
  const mat4 viewProjection = views.viewProjection[gl_ViewIndex];
  const vec4 a = viewProjection * vec4(inFrom, 1.0), b = viewProjection * vec4(inTo, 1.0);
  const vec2 pixels = views.viewport.xy;
  const vec2 screenA = a.xy / a.w * 0.5 * pixels, screenB = b.xy / b.w * 0.5 * pixels;
  const vec2 delta = screenB - screenA;
  const vec2 along = length(delta) > 1e-4 ? normalize(delta) : vec2(1.0, 0.0);
  const vec2 across = vec2(-along.y, along.x);
  const vec4 end = corner.x < 0.5 ? a : b;
  const vec2 offsetPixels = 0.5 * inWidth * (across * corner.y + along * (corner.x < 0.5 ? -1.0 : 1.0));
  // Pulled a little toward the eye, so that a curve drawn on a surface (a plane's cut through the bone)
  // is not hidden by the facets it lies on.
  gl_Position = vec4(end.xy + offsetPixels / (0.5 * pixels) * end.w, end.z - 0.0005 * end.w, end.w);
  colour = inColour;
}
