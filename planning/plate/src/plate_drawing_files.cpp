// The plate's drawing as the files cutting machines read: SVG in mm, AutoCAD R12 DXF in mm.
#include <fmt/format.h>

#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plate/plate_drawing.hpp"

namespace calvaria {
namespace {

constexpr double kMarginMm = 10.0;
constexpr double kCrossMm = 5.0;  // the reference cross's arms at the origin

std::string frameText(const PlateDrawing& d) {
  return fmt::format("origin ({:.3f}, {:.3f}, {:.3f}) mm, right ({:.5f}, {:.5f}, {:.5f}), up ({:.5f}, {:.5f}, {:.5f}), "
                     "press axis ({:.5f}, {:.5f}, {:.5f}) toward the viewer, LPS",
                     d.origin.x(), d.origin.y(), d.origin.z(), d.right.x(), d.right.y(), d.right.z(), d.up.x(), d.up.y(), d.up.z(),
                     d.axis.x(), d.axis.y(), d.axis.z());
}

// XML's five special characters.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void writePlateDrawingSvg(const PlateDrawing& d, const std::string& title, const std::filesystem::path& file) {
  // SVG's y runs down: the drawing's (x, y) at (x - left, top - y).
  const double left = std::min(d.low.x(), -kCrossMm) - kMarginMm, top = std::max(d.high.y(), kCrossMm) + kMarginMm;
  const double width = std::max(d.high.x(), kCrossMm) + kMarginMm - left, height = top - (std::min(d.low.y(), -kCrossMm) - kMarginMm);
  const auto path = [&](const std::vector<Eigen::Vector2d>& loop) {
    std::string data;
    for (std::size_t i = 0; i < loop.size(); ++i) data += fmt::format("{}{:.4f},{:.4f} ", i == 0 ? "M" : "L", loop[i].x() - left, top - loop[i].y());
    return data + "Z";
  };
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.3f}mm\" height=\"{1:.3f}mm\" viewBox=\"0 0 {0:.3f} {1:.3f}\">\n"
      "<title>{2}</title>\n<desc>Cutting outline of the plate seen down its press axis, 1:1 in mm; {3}</desc>\n",
      width, height, escaped(title), frameText(d));
  svg += fmt::format("<g id=\"cut\" fill=\"none\" stroke=\"#ff0000\" stroke-width=\"0.1\">\n<path id=\"outline\" d=\"{}\"/>\n", path(d.outline));
  for (std::size_t h = 0; h < d.holes.size(); ++h) svg += fmt::format("<path id=\"hole-{}\" d=\"{}\"/>\n", h + 1, path(d.holes[h]));
  svg += fmt::format(
      "</g>\n<g id=\"reference\" fill=\"none\" stroke=\"#0000ff\" stroke-width=\"0.1\">\n"
      "<path d=\"M{:.4f},{:.4f} L{:.4f},{:.4f} M{:.4f},{:.4f} L{:.4f},{:.4f}\"/>\n</g>\n</svg>\n",
      -kCrossMm - left, top, kCrossMm - left, top, -left, top - kCrossMm, -left, top + kCrossMm);
  writeFileAtomically(file, svg);
}

void writePlateDrawingDxf(const PlateDrawing& d, const std::string& title, const std::filesystem::path& file) {
  std::string dxf;
  const auto group = [&](int code, const std::string& value) { dxf += fmt::format("{}\n{}\n", code, value); };
  const auto number = [&](int code, double value) { group(code, fmt::format("{:.4f}", value)); };
  group(999, "Calvaria plate cutting outline: " + title);
  group(999, frameText(d));
  // The header says mm (R12 readers without $INSUNITS take the drawing's numbers as they are).
  group(0, "SECTION"), group(2, "HEADER"), group(9, "$ACADVER"), group(1, "AC1009"), group(9, "$INSUNITS"), group(70, "4");
  group(9, "$EXTMIN"), number(10, d.low.x()), number(20, d.low.y()), number(30, 0.0);
  group(9, "$EXTMAX"), number(10, d.high.x()), number(20, d.high.y()), number(30, 0.0);
  group(0, "ENDSEC");
  // No tables: the layers are made by the entities that name them, each entity's colour its own
  // (red to cut, blue for reference), as every R12 reader takes it.
  group(0, "SECTION"), group(2, "ENTITIES");
  const auto polyline = [&](const std::vector<Eigen::Vector2d>& loop, const char* layer) {
    group(0, "POLYLINE"), group(8, layer), group(62, "1"), group(66, "1"), number(10, 0.0), number(20, 0.0), number(30, 0.0), group(70, "1");
    for (const Eigen::Vector2d& q : loop) group(0, "VERTEX"), group(8, layer), number(10, q.x()), number(20, q.y()), number(30, 0.0);
    group(0, "SEQEND"), group(8, layer);
  };
  polyline(d.outline, "CUT");
  for (const auto& hole : d.holes) polyline(hole, "HOLES");
  const auto line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    group(0, "LINE"), group(8, "REFERENCE"), group(62, "5"), number(10, a.x()), number(20, a.y()), number(30, 0.0), number(11, b.x()),
        number(21, b.y()), number(31, 0.0);
  };
  line({-kCrossMm, 0.0}, {kCrossMm, 0.0});
  line({0.0, -kCrossMm}, {0.0, kCrossMm});
  group(0, "ENDSEC"), group(0, "EOF");
  writeFileAtomically(file, dxf);
}

}  // namespace calvaria
