#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// A headlight (so that whatever faces the viewer is lit) and a key light from the upper left that
// brings out the relief of bone; back faces in their own tint, so that a cut-open shell reads as one;
// colour maps for scalars; a highlight for the hovered and the selected object. Built twice: with
// SECTION_VIEW it also cuts away what lies on the section plane's far side and caps closed solids;
// with MARKER it takes each marker's colour from the vertex shader instead of the draw's.
#include "views.glsl"
#include "draw.glsl"
#include "colour_maps.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec4 normalAndScalar;
#ifdef MARKER
layout(location = 2) flat in vec4 markerColour;
#endif

layout(location = 0) out vec4 outColour;

// The headlight shines along the line of sight: one direction for the whole picture, which spares
// every pixel a normalisation and the vertex shader a position to pass on.
vec3 shade(vec3 base, vec3 normal) {
  const int view = gl_ViewIndex;
  const float headlight = max(dot(normal, views.toViewer[view].xyz), 0.0);
  const float key = max(dot(normal, views.keyLight[view].xyz), 0.0);
  float specular = max(dot(normal, views.halfway[view].xyz), 0.0);
  specular *= specular, specular *= specular, specular *= specular, specular *= specular, specular *= specular;  // ^32, cheaper than pow
  return base * (0.10 + 0.55 * headlight + 0.40 * key) + 0.10 * specular;
}

void main() {
#ifdef MARKER
  const vec4 baseColour = markerColour;
#else
  const vec4 baseColour = draw.colour;
#endif
  vec3 normal = normalize(normalAndScalar.xyz);
  vec3 base = draw.scalars.x > 0.5 ? colourMap(draw.scalars.x, normalAndScalar.w, draw.scalars.y, draw.scalars.z) : baseColour.rgb;
#ifdef SECTION_VIEW
  const vec3 planeNormal = views.section.xyz;
  if (dot(planeNormal, worldPosition) > views.section.w) discard;
  if (!gl_FrontFacing && draw.backColour.w > 0.5) {
    // The inside of a closed solid seen through the cut: where the nearest surface beyond the plane
    // is a back face, the eye looks into the bone there, so this pixel shows the cut face. (Its depth
    // stays the back face's: a surface in front of it still hides it.)
    outColour = vec4(shade(views.sectionCap.rgb, planeNormal), 1.0);
    return;
  }
#endif
  if (!gl_FrontFacing) {
    normal = -normal;
    base = draw.backColour.rgb;
  }
  vec3 colour = shade(base, normal);
  if (draw.scalars.w > 0.5) {
    const float rim = pow(1.0 - max(dot(normal, views.toViewer[gl_ViewIndex].xyz), 0.0), 2.0);
    colour = draw.scalars.w > 1.5 ? mix(colour, vec3(1.0, 0.55, 0.1), 0.25 + 0.6 * rim)  // selected: orange rim
                                  : colour + vec3(0.10, 0.16, 0.20) * (0.5 + rim);        // hovered: brighter, cool
  }
  outColour = vec4(colour, baseColour.a);
}
