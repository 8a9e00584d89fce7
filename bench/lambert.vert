#version 450
// The baseline renderer's only vertex shader: one matrix, positions and normals.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(push_constant) uniform Draw { mat4 viewProjection; } draw;
layout(location = 0) out vec3 normal;

void main() {
  normal = inNormal;
  gl_Position = draw.viewProjection * vec4(inPosition, 1.0);
}
