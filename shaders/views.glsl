// The uniform block every 3D shader shares: one camera per view (two with multiview, for the eyes of
// a headset), the lights, and the section plane.
layout(set = 0, binding = 0) uniform Views {
  mat4 viewProjection[2];
  vec4 eye[2];       // world position of each view's eye
  vec4 keyLight[2];  // world direction toward the key light, per view
  vec4 toViewer[2];  // world direction back along the view's line of sight (the headlight's)
  vec4 halfway[2];   // between toViewer and keyLight: the specular highlight's direction
  vec4 viewport;     // width, height in pixels
  vec4 section;      // plane normal (xyz) and offset (w): what lies on the normal's side is cut away
  vec4 sectionCap;   // cap colour (rgb) and whether the section is on (w > 0.5)
} views;
