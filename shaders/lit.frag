#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// A headlight (so that whatever faces the viewer is lit) and a key light from the upper left that
// brings out the relief of bone; back faces in their own tint, so that a cut-open shell reads as one;
// colour maps for scalars; a highlight for the hovered and the selected object. Built twice: with
// SECTION_VIEW it also cuts away what lies on the section plane's far side and caps closed solids;
// with MARKER it takes each marker's colour (per instance) instead of the draw's front and back
// colours, which mesh.vert hands on as flat inputs.
#include "views.glsl"
#include "draw.glsl"
#include "colour_maps.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec4 normalAndScalar;  // the normal in view space
#ifdef MARKER
layout(location = 2) flat in vec4 markerColour;
#else
layout(location = 2) flat in vec4 frontColour;
layout(location = 3) flat in vec3 backColour;
#endif

layout(location = 0) out vec4 outColour;

// Chosen per pipeline (specialisation constants), not per draw: lavapipe runs both sides of every
// branch for every pixel, so a colour map or highlight that a draw does not use would still cost.
// For the same reason the common path below selects instead of branching.
layout(constant_id = 0) const int kColourMap = 0;  // 0 none, 1 viridis, 2 diverging
layout(constant_id = 1) const int kHighlight = 0;  // 0 none, 1 hovered, 2 selected

// `normal` in view space, where the lights are constants (lighting.glsl).
vec3 shade(vec3 base, vec3 normal) {
  const float headlight = max(dot(normal, kToViewer), 0.0);
  const float key = max(dot(normal, kKeyLight), 0.0);
  float specular = max(dot(normal, kHalfway), 0.0);
  specular *= specular, specular *= specular, specular *= specular, specular *= specular, specular *= specular;  // ^32, cheaper than pow
  return base * (0.10 + 0.55 * headlight + 0.40 * key) + 0.10 * specular;
}

void main() {
#ifdef MARKER
  const vec4 baseColour = markerColour;
#else
  const vec4 baseColour = frontColour;
#endif
  const bool front = gl_FrontFacing;
#ifdef SECTION_VIEW
  const vec3 planeNormal = views.section.xyz;
  if (dot(planeNormal, worldPosition) > views.section.w) discard;
  if (!front && draw.backColour.w > 0.5) {
    // The inside of a closed solid seen through the cut: where the nearest surface beyond the plane
    // is a back face, the eye looks into the bone there, so this pixel shows the cut face. (Its depth
    // stays the back face's: a surface in front of it still hides it.)
    outColour = vec4(shade(views.sectionCap.rgb, views.sectionInView[gl_ViewIndex].xyz), 1.0);
    return;
  }
#endif
  const vec3 normal = normalize(normalAndScalar.xyz) * (front ? 1.0 : -1.0);
  vec3 base = kColourMap != 0 ? colourMap(kColourMap, normalAndScalar.w, draw.scalars.x, draw.scalars.y) : baseColour.rgb;
#ifdef MARKER
  base = front ? base : draw.backColour.rgb;
#else
  base = front ? base : backColour;
#endif
  vec3 colour = shade(base, normal);
  if (kHighlight != 0) {
    const float rim = pow(1.0 - max(dot(normal, kToViewer), 0.0), 2.0);
    colour = kHighlight == 2 ? mix(colour, vec3(1.0, 0.55, 0.1), 0.25 + 0.6 * rim)  // selected: orange rim
                             : colour + vec3(0.10, 0.16, 0.20) * (0.5 + rim);        // hovered: brighter, cool
  }
  outColour = vec4(colour, baseColour.a);
}
