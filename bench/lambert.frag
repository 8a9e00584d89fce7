#version 450
// The baseline renderer's only fragment shader: Lambert shading under one fixed light.
layout(location = 0) in vec3 normal;
layout(location = 0) out vec4 colour;

void main() {
  colour = vec4(vec3(0.89, 0.85, 0.76) * (0.1 + 0.9 * abs(dot(normalize(normal), normalize(vec3(0.3, -0.8, 0.5))))), 1.0);
}
