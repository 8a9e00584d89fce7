// The lights, fixed to the viewer and so constant in view space (x right, y up, z back toward the
// eye): a headlight along the line of sight and a key light from the upper left, a little in front.
// As constants they cost a fragment shader nothing to read; lavapipe pays for every uniform a
// fragment shader loads, at every pixel.
const vec3 kToViewer = vec3(0.0, 0.0, 1.0);
const vec3 kKeyLight = normalize(vec3(-0.45, 0.65, 0.6));
const vec3 kHalfway = normalize(kToViewer + kKeyLight);  // the specular highlight's direction
