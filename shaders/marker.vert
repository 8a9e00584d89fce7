#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Markers: one small sphere mesh drawn once per marker, placed, sized and coloured per instance.
#include "views.glsl"
#include "draw.glsl"

layout(location = 0) in vec3 inPosition;  // on the unit sphere
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inCentreRadius;  // per instance
layout(location = 3) in vec4 inColour;        // per instance

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec4 normalAndScalar;
layout(location = 2) flat out vec4 markerColour;

void main() {
  worldPosition = inCentreRadius.xyz + inCentreRadius.w * inPosition;
  normalAndScalar = vec4(mat3(views.viewRotation[gl_ViewIndex]) * inNormal, 0.0);  // in view space, for the lights
  markerColour = inColour;
  gl_Position = views.viewProjection[gl_ViewIndex] * vec4(worldPosition, 1.0);
}
