#version 450
// Dear ImGui's triangles: positions in pixels (y down), texture coordinates into the font atlas,
// and sRGB vertex colours.
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColour;

layout(push_constant) uniform Ui {
  vec2 scale;      // pixels to clip space...
  vec2 translate;  // ...and the offset
} ui;

layout(location = 0) out vec2 uv;
layout(location = 1) out vec4 colour;

void main() {
  uv = inUv;
  colour = inColour;
  gl_Position = vec4(inPosition * ui.scale + ui.translate, 0.0, 1.0);
}
