#version 450
// Headlight shading with a distinct tint on back faces, so that cut-open shells read as shells.
layout(location = 0) in vec3 worldNormal;
layout(location = 0) out vec4 outColor;

layout(constant_id = 0) const float kAmbient = 0.25;

void main() {
  const vec3 bone = vec3(0.89, 0.85, 0.74);
  const vec3 backTint = vec3(0.75, 0.45, 0.40);
  vec3 n = normalize(worldNormal);
  float diffuse = abs(n.z);
  vec3 base = gl_FrontFacing ? bone : backTint;
  outColor = vec4(base * (kAmbient + (1.0 - kAmbient) * diffuse), 1.0);
}
