#pragma once
// The flat, printable pattern of a strip template (template paper, figure 2e): every curve drawn as
// a straight line of its own length, the horizontal strip's three lines one above the other, each
// vertical strip standing across it at its arc-length position along the main curve, and the ends
// of each strip's three lines joined. The union of the strips is the outline cut out of the foil.
//
// Pattern coordinates are mm on the paper: x along the main curve from its start, y up (the main
// plane's normal), seen from outside the bone.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "calvaria/planning/strip_template/strip_template.hpp"

namespace calvaria {

struct FlatLine {
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
  double curveLengthMm = 0.0;  // the 3D curve's length, which the line keeps
  double length() const { return (end - start).norm(); }
};

struct FlatStrip {
  std::string id;
  std::array<FlatLine, 3> lines;          // by StripLine
  std::vector<Eigen::Vector2d> outline;   // counter-clockwise: the three lines' ends joined
  Eigen::Vector2d labelPosition = Eigen::Vector2d::Zero();  // where its id is printed
};

struct FlatPattern {
  std::vector<FlatStrip> strips;                            // as in the template
  std::vector<std::vector<Eigen::Vector2d>> cutOutline;     // the strips' union: outer rings, then any holes
  Eigen::AlignedBox2d bounds;
};

// Where each point of one of a strip's 3D curves lands on the pattern.
std::vector<Eigen::Vector2d> flatPoints(const StripTemplate& strips, const TemplateStrip& strip, StripLine line);

FlatPattern unfoldTemplate(const StripTemplate& strips);

}  // namespace calvaria
