#version 450
// Lit triangle meshes: positions and normals in object space, one rigid transform per draw.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

layout(push_constant) uniform Draw {
  mat4 model;
  mat4 viewProjection;
} draw;

layout(location = 0) out vec3 worldNormal;

void main() {
  worldNormal = mat3(draw.model) * inNormal;
  gl_Position = draw.viewProjection * draw.model * vec4(inPosition, 1.0);
}
