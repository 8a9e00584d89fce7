#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// A CT slice: a rectangle in the world, its six corners made from the push constants. With ON_SCREEN,
// a flat picture in a rectangle of the screen instead (a 2D slice view): `centre` then holds that
// rectangle in clip space and the matrix takes the picture's (-1..1, -1..1) to texture coordinates.
#include "views.glsl"

layout(push_constant) uniform Slice {
  mat4 textureFromWorld;  // ON_SCREEN: texture from picture
  vec4 centre;  // xyz, w: half width. ON_SCREEN: the rectangle's clip x0, y0, x1, y1
  vec4 right;   // xyz, w: half height
  vec4 down;    // xyz, w: window centre
  vec4 window;  // x: window width, y: threshold, z: preview it
} slice;

layout(location = 0) out vec3 textureCoordinate;

const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  const vec2 corner = kCorners[gl_VertexIndex];
#ifdef ON_SCREEN
  gl_Position = vec4(mix(slice.centre.xy, slice.centre.zw, 0.5 * (corner + 1.0)), 0.0, 1.0);
  textureCoordinate = (slice.textureFromWorld * vec4(corner, 0.0, 1.0)).xyz;
#else
  const vec3 world = slice.centre.xyz + corner.x * slice.centre.w * slice.right.xyz + corner.y * slice.right.w * slice.down.xyz;
  gl_Position = views.viewProjection[gl_ViewIndex] * vec4(world, 1.0);
  textureCoordinate = (slice.textureFromWorld * vec4(world, 1.0)).xyz;
#endif
}
