#version 450
#extension GL_EXT_multiview : require
// Dear ImGui's triangles on a panel placed in the world (the headset's menu on the off hand): its
// pixels (y down) taken to each view's clip space by a matrix per view.
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColour;

layout(push_constant) uniform Placement {
  mat4 clipFromPanel[2];
} placement;

layout(location = 0) out vec2 uv;
layout(location = 1) out vec4 colour;

void main() {
  uv = inUv;
  colour = inColour;
  gl_Position = placement.clipFromPanel[gl_ViewIndex] * vec4(inPosition, 0.0, 1.0);
}
