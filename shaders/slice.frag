#version 450
// A CT slice's pixel: the volume sampled (trilinear) where the pixel lies, in grey by the window,
// black outside the volume.
layout(set = 1, binding = 0) uniform sampler3D volume;

layout(push_constant) uniform Slice {
  mat4 textureFromWorld;
  vec4 centre;
  vec4 right;
  vec4 down;    // w: window centre
  vec4 window;  // x: window width, y: the threshold previewed, z: 1 to preview it
} slice;

layout(location = 0) in vec3 textureCoordinate;
layout(location = 0) out vec4 outColour;

void main() {
  if (any(lessThan(textureCoordinate, vec3(0.0))) || any(greaterThan(textureCoordinate, vec3(1.0)))) {
    outColour = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  const float value = texture(volume, textureCoordinate).r;
  const float grey = clamp((value - (slice.down.w - 0.5 * slice.window.x)) / max(slice.window.x, 1e-6), 0.0, 1.0);
  // The target is sRGB: a linear grey would darken the window's middle. Convert so that the picture's
  // grey is the window's value, as every CT viewer shows it.
  const float linear = grey <= 0.04045 ? grey / 12.92 : pow((grey + 0.055) / 1.055, 2.4);
  // What a threshold would make bone, tinted orange over the grey (selected, not branched: lavapipe
  // runs both sides of a branch anyway).
  const float tinted = slice.window.z * step(slice.window.y, value);
  outColour = vec4(mix(vec3(linear), vec3(1.0, 0.35, 0.05), 0.45 * tinted), 1.0);
}
