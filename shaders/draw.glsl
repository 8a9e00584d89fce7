// The push constants of the lit 3D draws (meshes and markers).
layout(push_constant) uniform Draw {
  mat4 model;
  vec4 colour;      // rgb, opacity
  vec4 backColour;  // rgb of back faces; w > 0.5: a closed solid, capped where the section cuts it
  vec4 scalars;     // colour map range: min (x), max (y); the map and the highlight are the pipeline's
} draw;
