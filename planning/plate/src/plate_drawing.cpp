#include "calvaria/planning/plate/plate_drawing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

double signedArea(const std::vector<Eigen::Vector2d>& loop) {
  double twice = 0.0;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) twice += loop[j].x() * loop[i].y() - loop[i].x() * loop[j].y();
  return 0.5 * twice;
}

// The hole's rim on the plate's inside (a circle square to its axis), as the drawing sees it.
std::vector<Eigen::Vector2d> holeRim(const PlateDrawing& drawing, const PlateHole& hole) {
  const Eigen::Vector3d a = hole.axis.unitOrthogonal(), b = hole.axis.cross(a);
  std::vector<Eigen::Vector2d> rim;
  for (int k = 0; k < kDrawingHoleSides; ++k) {
    const double angle = 2.0 * M_PI * k / kDrawingHoleSides;
    rim.push_back(drawing.flatten(hole.centre + 0.5 * hole.diameterMm * (std::cos(angle) * a + std::sin(angle) * b)));
  }
  if (signedArea(rim) < 0.0) std::reverse(rim.begin(), rim.end());
  return rim;
}

}  // namespace

PlateDrawing plateDrawing(const CranioplastyPlate& plate) {
  if (plate.outline.size() < 3) throw Error("plate drawing: the plate has no outline");
  PlateDrawing drawing;
  drawing.axis = plate.axis.normalized();
  const Eigen::Vector3d superior = Eigen::Vector3d::UnitZ(), anterior = -Eigen::Vector3d::UnitY();  // LPS
  const Eigen::Vector3d upward = std::abs(drawing.axis.dot(superior)) < std::cos(M_PI / 6.0) ? superior : anterior;
  drawing.up = (upward - upward.dot(drawing.axis) * drawing.axis).normalized();
  drawing.right = drawing.up.cross(drawing.axis);  // (right, up, axis) right-handed: seen from outside
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : plate.outline) sum += p;
  drawing.origin = sum / double(plate.outline.size());
  for (const Eigen::Vector3d& p : plate.outline) drawing.outline.push_back(drawing.flatten(p));
  if (signedArea(drawing.outline) < 0.0) std::reverse(drawing.outline.begin(), drawing.outline.end());
  for (const PlateHole& hole : plate.screwHoles) drawing.holes.push_back(holeRim(drawing, hole));
  for (const PlateHole& hole : plate.perforations) drawing.holes.push_back(holeRim(drawing, hole));
  drawing.low = drawing.high = drawing.outline.front();
  for (const Eigen::Vector2d& q : drawing.outline) drawing.low = drawing.low.cwiseMin(q), drawing.high = drawing.high.cwiseMax(q);
  return drawing;
}

}  // namespace calvaria
