#version 450
#extension GL_EXT_multiview : require
// The baseline's vertex shader for both eyes in one multiview pass: a matrix per view.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(push_constant) uniform Draw { mat4 viewProjection[2]; } draw;
layout(location = 0) out vec3 normal;

void main() {
  normal = inNormal;
  gl_Position = draw.viewProjection[gl_ViewIndex] * vec4(inPosition, 1.0);
}
