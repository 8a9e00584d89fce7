#version 450
// ImGui's colours are sRGB; the target stores linear light as sRGB, so they are made linear first.
layout(set = 0, binding = 0) uniform sampler2D atlas;
layout(location = 0) in vec2 uv;
layout(location = 1) in vec4 colour;
layout(location = 0) out vec4 outColour;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() { outColour = vec4(srgbToLinear(colour.rgb), colour.a) * texture(atlas, uv); }
