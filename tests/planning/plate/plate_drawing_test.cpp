// The plate's cutting outline: the outline and holes projected down the press axis, in a frame seen
// from outside with the patient's superior (or anterior) up, and the SVG and DXF files that carry it.
// On the 90 mm vault with a 25 mm defect, a 10 mm overlap: the drawn outline is the defect's grown by
// the overlap on the plane across the axis. Tolerances in mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/grown_polygon.hpp"
#include "calvaria/planning/plate/plate_drawing.hpp"
#include "synthetic_meshes.hpp"
#include "test_folder.hpp"

namespace calvaria {
namespace {

constexpr double kRadius = 90.0;

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

// The drawn outline is the defect's border, seen down the axis, grown by the overlap: every point
// the overlap from it (to the grid's interpolation), counter-clockwise, about the origin.
void expectTheGrownDefect(const CranioplastyPlate& plate, const PlateDrawing& drawing) {
  std::vector<Eigen::Vector2d> defect;
  for (const Eigen::Vector3d& p : plate.defectOutline) defect.push_back(drawing.flatten(p));
  for (const Eigen::Vector2d& q : drawing.outline) EXPECT_NEAR(signedDistanceToPolygon(defect, q), kPlateOverlapMm, 0.1);
  double twiceArea = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (std::size_t i = 0, j = drawing.outline.size() - 1; i < drawing.outline.size(); j = i++) {
    twiceArea += drawing.outline[j].x() * drawing.outline[i].y() - drawing.outline[i].x() * drawing.outline[j].y();
    centroid += drawing.outline[i] / double(drawing.outline.size());
  }
  EXPECT_GT(twiceArea, 0.0);
  EXPECT_LT(centroid.norm(), 1e-9);
  // Round: its area that of a circle through its mean radius, about 90 sin(25/90) + 10 mm.
  double meanRadius = 0.0;
  for (const Eigen::Vector2d& q : drawing.outline) meanRadius += q.norm() / double(drawing.outline.size());
  EXPECT_NEAR(meanRadius, kRadius * std::sin(25.0 / kRadius) + kPlateOverlapMm, 1.5);
  EXPECT_NEAR(0.5 * twiceArea, M_PI * meanRadius * meanRadius, 0.01 * M_PI * meanRadius * meanRadius);
}

// On the top of the head (the axis superior) the drawing's up is anterior and its right the
// patient's right; on the left side (the axis to the left) up is superior and right posterior.
TEST(PlateDrawing, FrameIsSeenFromOutsideWithTheHeadUp) {
  const testing::CutSphere top = testing::sphereWithDefect(kRadius, 25.0, 25.0, Eigen::Vector3d::UnitZ());
  const CranioplastyPlate onTop = makePlate(top.skull, top.cap);
  const PlateDrawing fromAbove = plateDrawing(onTop);
  EXPECT_NEAR(fromAbove.axis.z(), 1.0, 1e-3);
  EXPECT_NEAR(fromAbove.up.dot(-Eigen::Vector3d::UnitY()), 1.0, 1e-3);
  EXPECT_NEAR(fromAbove.right.dot(-Eigen::Vector3d::UnitX()), 1.0, 1e-3);
  EXPECT_NEAR(fromAbove.right.cross(fromAbove.up).dot(fromAbove.axis), 1.0, 1e-12);
  expectTheGrownDefect(onTop, fromAbove);

  const testing::CutSphere side = testing::sphereWithDefect(kRadius, 25.0, 25.0, Eigen::Vector3d::UnitX());
  const CranioplastyPlate onTheLeft = makePlate(side.skull, side.cap);
  const PlateDrawing fromTheLeft = plateDrawing(onTheLeft);
  EXPECT_NEAR(fromTheLeft.up.z(), 1.0, 1e-3);
  EXPECT_NEAR(fromTheLeft.right.y(), 1.0, 1e-3);
  expectTheGrownDefect(onTheLeft, fromTheLeft);
}

// A screw hole's rim seen down the axis: an ellipse about its centre's projection, as wide as the
// hole across the tilt and narrower by the tilt's cosine along it.
TEST(PlateDrawing, HolesAreTheirRimsSeenDownTheAxis) {
  const testing::CutSphere cut = testing::sphereWithDefect(kRadius, 25.0, 25.0, Eigen::Vector3d::UnitZ());
  PlateOptions options;
  options.screwSpacingMm = 15.0;
  options.perforationSpacingMm = 8.0;
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap, options);
  const PlateDrawing drawing = plateDrawing(plate);
  ASSERT_EQ(drawing.holes.size(), plate.screwHoles.size() + plate.perforations.size());
  for (std::size_t h = 0; h < plate.screwHoles.size(); ++h) {
    const PlateHole& hole = plate.screwHoles[h];
    const Eigen::Vector2d centre = drawing.flatten(hole.centre);
    double widest = 0.0, narrowest = 1e9;
    for (const Eigen::Vector2d& q : drawing.holes[h]) widest = std::max(widest, (q - centre).norm()), narrowest = std::min(narrowest, (q - centre).norm());
    EXPECT_NEAR(widest, 0.5 * hole.diameterMm, 1e-3);
    EXPECT_NEAR(narrowest, 0.5 * hole.diameterMm * std::abs(hole.axis.dot(drawing.axis)), 2e-3);
    EXPECT_LT(centre.norm(), drawing.high.x());  // inside the outline's bounds
  }
}

// Both files at 1:1 in mm: the SVG's size the outline's with its margins, one path per loop; the DXF
// an R12 file with one closed polyline per loop, its vertices the drawing's to 0.0001 mm.
TEST(PlateDrawing, SvgAndDxfCarryEveryLoop) {
  const testing::CutSphere cut = testing::sphereWithDefect(kRadius, 25.0, 25.0, Eigen::Vector3d::UnitZ());
  PlateOptions options;
  options.perforationSpacingMm = 8.0;
  const PlateDrawing drawing = plateDrawing(makePlate(cut.skull, cut.cap, options));
  const std::filesystem::path folder = testing::freshTestFolder("calvaria_plate_drawing");
  writePlateDrawingSvg(drawing, "plate & <test>", folder / "outline.svg");
  writePlateDrawingDxf(drawing, "plate", folder / "outline.dxf");
  const std::string svg = contents(folder / "outline.svg");
  EXPECT_EQ(occurrences(svg, "<path id=\"hole-"), drawing.holes.size());
  EXPECT_EQ(occurrences(svg, "<path id=\"outline\""), 1u);
  EXPECT_NE(svg.find("<title>plate &amp; &lt;test&gt;</title>"), std::string::npos);
  // 1:1: the outline's width and the 10 mm margins either side.
  char width[64];
  std::snprintf(width, sizeof width, "width=\"%.3fmm\"", drawing.high.x() - drawing.low.x() + 20.0);
  EXPECT_NE(svg.find(width), std::string::npos) << width;

  const std::string dxf = contents(folder / "outline.dxf");
  EXPECT_EQ(occurrences(dxf, "\nPOLYLINE\n"), drawing.holes.size() + 1);
  EXPECT_EQ(occurrences(dxf, "\nSEQEND\n"), drawing.holes.size() + 1);
  EXPECT_EQ(dxf.substr(dxf.size() - 7), "\n0\nEOF\n");
  // The outline's vertices, in order, after the first POLYLINE.
  std::istringstream lines(dxf.substr(dxf.find("\nPOLYLINE\n")));
  std::string code, value;
  std::vector<Eigen::Vector2d> read;
  bool inVertex = false;
  while (std::getline(lines, code) && std::getline(lines, value) && value != "SEQEND") {
    if (code == "0") inVertex = value == "VERTEX";
    if (inVertex && code == "10") read.emplace_back(std::stod(value), 0.0);
    if (inVertex && code == "20") read.back().y() = std::stod(value);
  }
  ASSERT_EQ(read.size(), drawing.outline.size());
  for (std::size_t i = 0; i < read.size(); ++i) EXPECT_LT((read[i] - drawing.outline[i]).norm(), 1e-4);
  std::filesystem::remove_all(folder);
}

TEST(PlateDrawing, APlateWithoutOutlineIsRefused) { EXPECT_THROW(plateDrawing(CranioplastyPlate{}), Error); }

}  // namespace
}  // namespace calvaria
