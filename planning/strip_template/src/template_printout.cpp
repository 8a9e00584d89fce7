#include "calvaria/planning/strip_template/template_printout.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"

namespace calvaria {

PaperDimensions paperDimensions(PaperSize paper) {
  return paper == PaperSize::A4 ? PaperDimensions{210.0, 297.0} : PaperDimensions{215.9, 279.4};
}
const char* paperSizeName(PaperSize paper) { return paper == PaperSize::A4 ? "a4" : "letter"; }
std::optional<PaperSize> paperSizeNamed(const std::string& name) {
  if (name == "a4") return PaperSize::A4;
  if (name == "letter") return PaperSize::Letter;
  return std::nullopt;
}

namespace {

constexpr double kPointsPerMm = 72.0 / 25.4;
constexpr double kMarginMm = 10.0;
constexpr double kHeaderMm = 34.0;   // title, plan, instructions and the scale bar
constexpr double kPaddingMm = 4.0;   // around the pattern
constexpr double kLineGapMm = 3.8;   // between lines of small text
constexpr int kDistanceColumns = 3;
constexpr const char* kFont = "DejaVu Sans";

// Where the pattern lands on a sheet: the pattern point `windowTopLeft` (its smallest x, largest
// y) at the top-left of the sheet's pattern area, y turned to run down the paper.
struct SheetLayout {
  double widthMm = 0.0, heightMm = 0.0;
  Eigen::AlignedBox2d area;                  // the pattern area on the paper, mm from the top-left
  Eigen::Vector2d windowTopLeft = Eigen::Vector2d::Zero();
  std::string sheetText;                     // "sheet 2 of 4 (row 1, column 2)"
  bool registrationMarks = false;

  Eigen::Vector2d toPaper(const Eigen::Vector2d& p) const {
    return {area.min().x() + (p.x() - windowTopLeft.x()), area.min().y() + (windowTopLeft.y() - p.y())};
  }
};

double footerHeight(const TemplatePrintout& printout) {
  if (printout.distances.empty()) return 2.0 * kLineGapMm;
  const auto rows = static_cast<double>((printout.distances.size() + kDistanceColumns - 1) / kDistanceColumns);
  return (rows + 2.0) * kLineGapMm;
}

void setFont(cairo_t* cr, double sizeMm, bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, sizeMm);
}

void text(cairo_t* cr, double x, double y, const std::string& line) {
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, line.c_str());
}

void centredText(cairo_t* cr, const Eigen::Vector2d& at, const std::string& line) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, line.c_str(), &extents);
  text(cr, at.x() - extents.x_advance / 2.0, at.y() + extents.height / 2.0, line);
}

void strokeLine(cairo_t* cr, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  cairo_move_to(cr, a.x(), a.y());
  cairo_line_to(cr, b.x(), b.y());
  cairo_stroke(cr);
}

void drawHeader(cairo_t* cr, const TemplatePrintout& printout, const SheetLayout& sheet) {
  const double x = kMarginMm;
  cairo_set_source_rgb(cr, 0, 0, 0);
  setFont(cr, 4.8, true);
  text(cr, x, kMarginMm + 4.5, "Strip cutting template: " + printout.segmentName);
  setFont(cr, 3.0);
  text(cr, x, kMarginMm + 9.5,
       fmt::format("plan {} · {} · strips {:g} mm wide · {}", printout.planId, printout.planDate, printout.stripWidthMm, sheet.sheetText));
  text(cr, x, kMarginMm + 13.5, "Print at actual size (100 %, no fitting to the page): the bar below must measure 100 mm.");
  text(cr, x, kMarginMm + 17.3, "Cut along the bold outline. Dashed: the strips' centres; circles: their ends, where the border is marked.");
  // The scale bar, with a tick every 10 mm.
  const double barY = kMarginMm + 24.0;
  cairo_set_line_width(cr, 0.5);
  strokeLine(cr, {x, barY}, {x + kScaleBarMm, barY});
  cairo_set_line_width(cr, 0.25);
  for (int mm = 0; mm <= static_cast<int>(kScaleBarMm); mm += 10) {
    const double tick = (mm % 50 == 0) ? 3.0 : 1.8;
    strokeLine(cr, {x + mm, barY - tick}, {x + mm, barY});
  }
  setFont(cr, 3.0);
  text(cr, x + kScaleBarMm + 3.0, barY + 1.0, fmt::format("{:g} mm", kScaleBarMm));
}

void drawFooter(cairo_t* cr, const TemplatePrintout& printout, const SheetLayout& sheet) {
  double y = sheet.heightMm - kMarginMm - footerHeight(printout) + kLineGapMm;
  cairo_set_source_rgb(cr, 0, 0, 0);
  setFont(cr, 3.0, true);
  if (printout.distances.empty()) {
    text(cr, kMarginMm, y, "Positioning: no reference points in the plan");
    return;
  }
  text(cr, kMarginMm, y, "Positioning: straight-line (calliper) distances from the strip ends to the reference points");
  setFont(cr, 2.8);
  const double columnWidth = (sheet.widthMm - 2.0 * kMarginMm) / kDistanceColumns;
  const std::size_t rows = (printout.distances.size() + kDistanceColumns - 1) / kDistanceColumns;
  for (std::size_t k = 0; k < printout.distances.size(); ++k) {
    const PositioningDistance& distance = printout.distances[k];
    const double column = static_cast<double>(k / rows), row = static_cast<double>(k % rows);
    text(cr, kMarginMm + column * columnWidth, y + (row + 1.2) * kLineGapMm,
         fmt::format("{} → {}: {:.1f} mm", distance.end, distance.reference, distance.distanceMm));
  }
}

void drawPattern(cairo_t* cr, const FlatPattern& pattern, const TemplatePrintout& printout, const SheetLayout& sheet) {
  cairo_save(cr);
  cairo_rectangle(cr, sheet.area.min().x(), sheet.area.min().y(), sheet.area.sizes().x(), sheet.area.sizes().y());
  cairo_clip(cr);
  if (sheet.registrationMarks) {
    // A cross every 20 mm of the pattern: on overlapping sheets they fall on each other.
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 0.15);
    const Eigen::Vector2d from = pattern.bounds.min() - Eigen::Vector2d::Constant(kPaddingMm);
    const Eigen::Vector2d to = pattern.bounds.max() + Eigen::Vector2d::Constant(kPaddingMm);
    for (double x = std::floor(from.x() / 20.0) * 20.0; x <= to.x(); x += 20.0)
      for (double y = std::floor(from.y() / 20.0) * 20.0; y <= to.y(); y += 20.0) {
        const Eigen::Vector2d at = sheet.toPaper({x, y});
        strokeLine(cr, at - Eigen::Vector2d(1.5, 0.0), at + Eigen::Vector2d(1.5, 0.0));
        strokeLine(cr, at - Eigen::Vector2d(0.0, 1.5), at + Eigen::Vector2d(0.0, 1.5));
      }
  }
  // The strips' lines: sides thin, centres dashed.
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  for (const FlatStrip& strip : pattern.strips)
    for (const StripLine line : {kLowSideLine, kHighSideLine, kCentreLine}) {
      const double dash[] = {2.0, 1.2};
      cairo_set_dash(cr, dash, line == kCentreLine ? 2 : 0, 0.0);
      cairo_set_line_width(cr, line == kCentreLine ? 0.2 : 0.12);
      const FlatLine& drawn = strip.lines[static_cast<std::size_t>(line)];
      strokeLine(cr, sheet.toPaper(drawn.start), sheet.toPaper(drawn.end));
    }
  cairo_set_dash(cr, nullptr, 0, 0.0);
  // The cut-here outline.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 0.45);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  for (const std::vector<Eigen::Vector2d>& ring : pattern.cutOutline) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector2d at = sheet.toPaper(ring[k]);
      if (k == 0) cairo_move_to(cr, at.x(), at.y());
      else cairo_line_to(cr, at.x(), at.y());
    }
    cairo_close_path(cr);
    cairo_stroke(cr);
  }
  // The strips' ids, and their ends with theirs.
  setFont(cr, 2.6, true);
  for (const FlatStrip& strip : pattern.strips) centredText(cr, sheet.toPaper(strip.labelPosition), strip.id);
  setFont(cr, 2.0);
  cairo_set_line_width(cr, 0.15);
  for (const StripEnd& end : printout.ends) {
    const Eigen::Vector2d at = sheet.toPaper(end.flat);
    cairo_new_sub_path(cr);
    cairo_arc(cr, at.x(), at.y(), 0.7, 0.0, 2.0 * EIGEN_PI);
    cairo_stroke(cr);
    // The id outside the strip: beyond the end along the centre line.
    const bool isStart = end.id.back() == '1';
    const bool horizontal = end.id.front() == 'H';
    const Eigen::Vector2d away = horizontal ? Eigen::Vector2d(isStart ? -3.5 : 3.5, 0.0) : Eigen::Vector2d(0.0, isStart ? 3.0 : -3.0);
    centredText(cr, at + away, end.id);
  }
  cairo_restore(cr);
}

void drawSheet(cairo_t* cr, const FlatPattern& pattern, const TemplatePrintout& printout, const SheetLayout& sheet) {
  drawHeader(cr, printout, sheet);
  drawPattern(cr, pattern, printout, sheet);
  drawFooter(cr, printout, sheet);
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void finish(cairo_t* cr, cairo_surface_t* surface, const std::filesystem::path& file) {
  const cairo_status_t drawing = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t writing = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (drawing != CAIRO_STATUS_SUCCESS || writing != CAIRO_STATUS_SUCCESS)
    throw FileError(file, std::string("cannot draw the template: ") + cairo_status_to_string(drawing != CAIRO_STATUS_SUCCESS ? drawing : writing));
}

Eigen::Vector2d patternSize(const FlatPattern& pattern) { return pattern.bounds.sizes() + Eigen::Vector2d::Constant(2.0 * kPaddingMm); }

std::string pdfBytes(const FlatPattern& pattern, const TemplatePrintout& printout, const std::filesystem::path& file, PrintoutSheets& sheets) {
  const PaperDimensions paper = paperDimensions(printout.paper);
  SheetLayout sheet;
  sheet.widthMm = paper.widthMm, sheet.heightMm = paper.heightMm;
  sheet.area = Eigen::AlignedBox2d(Eigen::Vector2d(kMarginMm, kMarginMm + kHeaderMm),
                                   Eigen::Vector2d(paper.widthMm - kMarginMm, paper.heightMm - kMarginMm - footerHeight(printout)));
  const Eigen::Vector2d area = sheet.area.sizes(), size = patternSize(pattern);
  const auto tiles = [&](double needed, double available) {
    return needed <= available ? 1 : static_cast<int>(std::ceil((needed - kTileOverlapMm) / (available - kTileOverlapMm)));
  };
  sheets.columns = tiles(size.x(), area.x());
  sheets.rows = tiles(size.y(), area.y());

  std::string bytes;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(appendBytes, &bytes, paper.widthMm * kPointsPerMm, paper.heightMm * kPointsPerMm);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, ("Strip cutting template: " + printout.segmentName).c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT, ("plan " + printout.planId).c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "Calvaria");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, (printout.planDate + "T00:00:00").c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_MOD_DATE, (printout.planDate + "T00:00:00").c_str());
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, kPointsPerMm, kPointsPerMm);  // draw in mm
  for (int row = 0; row < sheets.rows; ++row)
    for (int column = 0; column < sheets.columns; ++column) {
      if (sheets.pages() == 1) {
        // One sheet: the pattern in the middle of the area.
        const Eigen::Vector2d centre = pattern.bounds.center();
        sheet.windowTopLeft = {centre.x() - area.x() / 2.0, centre.y() + area.y() / 2.0};
        sheet.sheetText = "sheet 1 of 1";
      } else {
        sheet.windowTopLeft = {pattern.bounds.min().x() - kPaddingMm + column * (area.x() - kTileOverlapMm),
                               pattern.bounds.max().y() + kPaddingMm - row * (area.y() - kTileOverlapMm)};
        sheet.sheetText = fmt::format("sheet {} of {} (row {}, column {}; {:g} mm overlap, crosses on crosses)", row * sheets.columns + column + 1,
                                      sheets.pages(), row + 1, column + 1, kTileOverlapMm);
        sheet.registrationMarks = true;
      }
      drawSheet(cr, pattern, printout, sheet);
      cairo_show_page(cr);
    }
  finish(cr, surface, file);
  return bytes;
}

// Cairo numbers the SVG's surfaces, clips and masks with counters that run over the whole process;
// renumbered in order of appearance, the same pattern gives the same file in any process.
std::string renumberSvgIds(const std::string& svg) {
  static const std::regex id(R"(\b(surface|clip|mask|pattern|image|source)([0-9]+)\b)");
  std::map<std::string, std::string> renumbered;
  std::map<std::string, int> countByKind;
  std::string out;
  auto last = svg.cbegin();
  for (std::sregex_iterator it(svg.begin(), svg.end(), id), end; it != end; ++it) {
    const std::smatch& match = *it;
    out.append(last, match[0].first);
    const auto [found, inserted] = renumbered.try_emplace(match[0].str());
    if (inserted) found->second = match[1].str() + std::to_string(++countByKind[match[1].str()]);
    out += found->second;
    last = match[0].second;
  }
  out.append(last, svg.cend());
  return out;
}

std::string svgBytes(const FlatPattern& pattern, const TemplatePrintout& printout, const std::filesystem::path& file) {
  const Eigen::Vector2d size = patternSize(pattern);
  SheetLayout sheet;
  sheet.widthMm = std::max(size.x() + 2.0 * kMarginMm, 190.0);  // room for the header's lines
  sheet.heightMm = kMarginMm + kHeaderMm + size.y() + footerHeight(printout) + kMarginMm;
  sheet.area = Eigen::AlignedBox2d(Eigen::Vector2d(kMarginMm, kMarginMm + kHeaderMm), Eigen::Vector2d(sheet.widthMm - kMarginMm, kMarginMm + kHeaderMm + size.y()));
  sheet.windowTopLeft = {pattern.bounds.center().x() - sheet.area.sizes().x() / 2.0, pattern.bounds.max().y() + kPaddingMm};
  sheet.sheetText = "whole pattern";
  std::string bytes;
  // The document's unit is the mm, and one unit of the drawing is one mm.
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(appendBytes, &bytes, sheet.widthMm, sheet.heightMm);
  cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_MM);
  cairo_t* cr = cairo_create(surface);
  drawSheet(cr, pattern, printout, sheet);
  finish(cr, surface, file);
  return renumberSvgIds(bytes);
}

}  // namespace

PrintoutSheets writeTemplatePrintout(const FlatPattern& pattern, const TemplatePrintout& printout, const std::filesystem::path& pdfFile,
                                     const std::filesystem::path& svgFile) {
  if (!std::regex_match(printout.planDate, std::regex(R"(\d{4}-\d{2}-\d{2})")))
    throw Error(fmt::format("the plan's date '{}' is not YYYY-MM-DD; the template prints it", printout.planDate));
  if (pattern.strips.empty()) throw Error("the template has no strips to print");
  PrintoutSheets sheets;
  const std::string pdf = pdfBytes(pattern, printout, pdfFile, sheets);
  const std::string svg = svgBytes(pattern, printout, svgFile);
  writeFileAtomically(pdfFile, pdf);
  writeFileAtomically(svgFile, svg);
  return sheets;
}

}  // namespace calvaria
