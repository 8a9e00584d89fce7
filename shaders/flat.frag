#version 450
// Unlit colour, for lines, points, text and the legend.
layout(location = 0) in vec4 colour;
layout(location = 0) out vec4 outColour;

void main() { outColour = colour; }
