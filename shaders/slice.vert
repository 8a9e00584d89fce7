#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// A CT slice: a rectangle in the world, its six corners made from the push constants.
#include "views.glsl"

layout(push_constant) uniform Slice {
  mat4 textureFromWorld;
  vec4 centre;  // xyz, w: half width
  vec4 right;   // xyz, w: half height
  vec4 down;    // xyz, w: window centre
  vec4 window;  // x: window width, y: threshold, z: preview it
} slice;

layout(location = 0) out vec3 textureCoordinate;

const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  const vec2 corner = kCorners[gl_VertexIndex];
  const vec3 world = slice.centre.xyz + corner.x * slice.centre.w * slice.right.xyz + corner.y * slice.right.w * slice.down.xyz;
  gl_Position = views.viewProjection[gl_ViewIndex] * vec4(world, 1.0);
  textureCoordinate = (slice.textureFromWorld * vec4(world, 1.0)).xyz;
}
