#pragma once
// The plate's outline for cutting (the plate paper's conclusion: the numerically known outline for a
// wire-EDM, with reference points to position the work). The hydroformed blank sits on its die and
// a wire or beam along the press axis cuts it: what it follows is the plate's outline and holes
// projected along the axis onto the plane square to it. The drawing is in mm in a frame seen from
// outside the head down the axis, up the patient's superior (anterior where the axis is within 30°
// of superior), its origin the outline's centroid: a cross there and the frame in LPS, to place the
// drawing back on the plate and the die.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "calvaria/planning/plate/cranioplasty_plate.hpp"

namespace calvaria {

struct PlateDrawing {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // LPS, mm: (0, 0) of the drawing
  Eigen::Vector3d right = Eigen::Vector3d::UnitX(), up = Eigen::Vector3d::UnitY(), axis = Eigen::Vector3d::UnitZ();  // unit, LPS
  std::vector<Eigen::Vector2d> outline;             // closed (last point not repeated), counter-clockwise
  std::vector<std::vector<Eigen::Vector2d>> holes;  // the screw holes, then the perforations; each closed
  Eigen::Vector2d low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();  // the outline's bounds
  // The drawing's point of an LPS point (along the axis onto the plane).
  Eigen::Vector2d flatten(const Eigen::Vector3d& p) const { return {right.dot(p - origin), up.dot(p - origin)}; }
};

inline constexpr int kDrawingHoleSides = 48;

// Throws Error for a plate without an outline.
PlateDrawing plateDrawing(const CranioplastyPlate& plate);

// The drawing as SVG (mm, 1:1: the cut in one group, the reference cross in another, the frame in
// its description) and as DXF (AutoCAD R12, mm: closed polylines on layers CUT and HOLES, the cross
// on REFERENCE), each written atomically. `title` names the plate in both.
void writePlateDrawingSvg(const PlateDrawing& drawing, const std::string& title, const std::filesystem::path& file);
void writePlateDrawingDxf(const PlateDrawing& drawing, const std::string& title, const std::filesystem::path& file);

}  // namespace calvaria
