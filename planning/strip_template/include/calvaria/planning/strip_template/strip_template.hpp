#pragma once
// A strip cutting template on a bone segment (template paper, figure 2b–d). The surgeon indicates a
// sequence of points on the segment; the main cutting plane passes near them, perpendicular to the
// bone, and cuts the segment's outer surface in the main intersection curve. At each point indicated
// on that curve a cross-plane stands normal to the main plane and to the curve. Every strip is the
// band between two planes parallel to its own at half the strip width on either side; its three
// curves (the centre and the two sides) run across the segment to its border.
//
//   surface      the segment's outer surface (outer_surface.hpp), outward normals, mm
//   mainPoints   two or more points on it, in order: the main curve runs from the first to the last,
//                or from the last to the first where that puts the pattern's "up" towards the top of
//                the head (LPS +z), so that the pattern prints right side up
//   crossPoints  points on (or near) the main curve, one per vertical strip
//   →            the main plane and the strips: "H" along the main curve, then "V1", "V2", … in order
//                along it

#include <array>
#include <span>
#include <string>
#include <vector>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/geometry/polyline.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

inline constexpr double kStripWidthMm = 5.0;  // the template paper's strips (4 mm on the small orbital rim)
// How far an indicated point may lie from the outer surface.
inline constexpr double kTemplatePointToleranceMm = 2.0;
// How far a main or cross point may lie from the main curve: the main points only indicate the
// plane, which stands perpendicular to the bone, so a row of clicks across an inclined forehead lies
// a few mm off it at its ends, and a cross point is taken where the curve passes nearest it; farther,
// the points do not describe one plane, or the click was not meant for the curve.
inline constexpr double kOffCurveToleranceMm = 5.0;

struct StripTemplateOptions {
  double stripWidthMm = kStripWidthMm;
};

enum class StripKind { Horizontal, Vertical };

// Which of a strip's three curves: its centre, the side behind its plane's normal (at −w/2), the side
// in front of it (at +w/2).
enum StripLine { kCentreLine = 0, kLowSideLine = 1, kHighSideLine = 2 };

struct TemplateStrip {
  std::string id;
  StripKind kind = StripKind::Horizontal;
  Plane plane;  // the centre's plane: the main plane, or a cross-plane (normal along the main curve)
  // The three curves on the surface, indexed by StripLine. The horizontal strip's run along the main
  // curve; a vertical strip's run from below the main plane to above it (along its normal).
  std::array<Polyline, 3> lines;
  double mainPosition = 0.0;         // vertical: arc length along the main curve to the strip's centre
  std::array<double, 3> crossing{};  // vertical: arc length along each line to where it meets the main plane
};

struct StripTemplate {
  Plane mainPlane;              // its normal points "up" (to the horizontal strip's high line), (along the curve) × up outward
  double mainPlaneRmsMm = 0.0;  // of the indicated points from the main plane
  double stripWidthMm = kStripWidthMm;
  std::vector<TemplateStrip> strips;  // the horizontal strip first

  const TemplateStrip& mainStrip() const { return strips.front(); }
};

// Throws Error, saying which point or strip, for fewer than two main points, a point farther than
// kTemplatePointToleranceMm off the surface or kOffCurveToleranceMm off the main curve, a plane that
// misses the segment
// or cuts it in a closed loop, strips that overlap or run off the main curve's ends, and a strip
// width the segment is too narrow for.
StripTemplate makeStripTemplate(const TriMesh& surface, std::span<const Eigen::Vector3d> mainPoints,
                                std::span<const Eigen::Vector3d> crossPoints, const StripTemplateOptions& options = {});

}  // namespace calvaria
