// Colour maps for per-vertex scalars, as nine sRGB control points linearly interpolated. The same
// tables are in renderer/src/colour_map.cpp (the legend); change both together.
const vec3 kViridis[9] = vec3[9](vec3(0.267004, 0.004874, 0.329415), vec3(0.278826, 0.175490, 0.483397),
                                 vec3(0.229739, 0.322361, 0.545706), vec3(0.172719, 0.448791, 0.557885),
                                 vec3(0.127568, 0.566949, 0.550556), vec3(0.157851, 0.683765, 0.501686),
                                 vec3(0.369214, 0.788888, 0.382914), vec3(0.678489, 0.863742, 0.189503),
                                 vec3(0.993248, 0.906157, 0.143936));
// Blue (below, negative) through white to red (above, positive): ColorBrewer RdBu, reversed.
const vec3 kDiverging[9] = vec3[9](vec3(0.129, 0.400, 0.675), vec3(0.263, 0.576, 0.765), vec3(0.573, 0.773, 0.871),
                                   vec3(0.820, 0.898, 0.941), vec3(0.969, 0.969, 0.969), vec3(0.992, 0.859, 0.780),
                                   vec3(0.957, 0.647, 0.510), vec3(0.839, 0.376, 0.302), vec3(0.698, 0.094, 0.169));

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

// Linear RGB of `value` in [low, high] through map 1 (viridis) or 2 (diverging).
vec3 colourMap(int map, float value, float low, float high) {
  const float t = clamp((value - low) / max(high - low, 1e-12), 0.0, 1.0) * 8.0;
  const int i = min(int(floor(t)), 7);
  const float f = t - float(i);
  const vec3 c = map == 1 ? mix(kViridis[i], kViridis[i + 1], f) : mix(kDiverging[i], kDiverging[i + 1], f);
  return srgbToLinear(c);
}
