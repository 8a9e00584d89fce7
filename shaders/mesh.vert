#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Lit triangle meshes: positions, normals and (for colour maps) scalars in object space, one rigid
// transform per draw. The normal goes on in view space, where the lights are constants.
#include "views.glsl"
#include "draw.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in float inScalar;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec4 normalAndScalar;  // packed: every interpolated output costs per pixel
// The draw's colours handed on as flat inputs: lavapipe makes a fragment shader pay for each uniform
// it loads at every pixel, and a flat input far less.
layout(location = 2) flat out vec4 frontColour;
layout(location = 3) flat out vec3 backColour;

void main() {
  const vec4 world = draw.model * vec4(inPosition, 1.0);
  worldPosition = world.xyz;
  // Rigid motions only: no inverse transpose needed for the normal. In view space, for the lights.
  normalAndScalar = vec4(mat3(views.viewRotation[gl_ViewIndex]) * (mat3(draw.model) * inNormal), inScalar);
  frontColour = draw.colour;
  backColour = draw.backColour.rgb;
  gl_Position = views.viewProjection[gl_ViewIndex] * world;
}
