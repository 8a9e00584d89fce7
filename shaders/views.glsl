// The uniform block every 3D shader shares: one camera per view (two with multiview, for the eyes of
// a headset) and the section plane. The lights are fixed to the viewer, so lit shaders work in view
// space, where they are constants (lighting.glsl).
layout(set = 0, binding = 0) uniform Views {
  mat4 viewProjection[2];
  mat4 viewRotation[2];  // world directions into each view's own axes (x right, y up, z back to the eye)
  vec4 eye[2];           // world position of each view's eye
  vec4 sectionInView[2]; // the section plane's normal in each view's axes (for the lighting of its cap)
  vec4 viewport;     // width, height in pixels
  vec4 section;      // plane normal (xyz) and offset (w): what lies on the normal's side is cut away
  vec4 sectionCap;   // cap colour (rgb) and whether the section is on (w > 0.5)
} views;
