#include "calvaria/planning/compare/comparison_page.hpp"

#include <cairo-pdf.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/compare/comparison_report.hpp"
#include "calvaria/planning/io/file_io.hpp"

namespace calvaria {
namespace {

constexpr const char* kFont = "DejaVu Sans";
constexpr const char* kMonospace = "DejaVu Sans Mono";
constexpr double kPointsPerMm = 72.0 / 25.4;
constexpr double kPageWidthMm = 210.0, kPageHeightMm = 297.0, kMarginMm = 15.0;

struct Box {
  double x, y, width, height;
};

void setFont(cairo_t* cr, double size, bool bold = false, const char* face = kFont) {
  cairo_select_font_face(cr, face, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double textWidth(cairo_t* cr, const std::string& line) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, line.c_str(), &extents);
  return extents.x_advance;
}

// `align`: 0 left, 0.5 centred, 1 right of x.
void text(cairo_t* cr, double x, double y, const std::string& line, double align = 0.0) {
  cairo_move_to(cr, x - align * textWidth(cr, line), y);
  cairo_show_text(cr, line.c_str());
}

// Blue below zero, white at zero, red above: the colour maps' diverging scheme, so the bars and the
// maps read alike.
void setDivergingColour(cairo_t* cr, double t) {
  t = std::clamp(t, -1.0, 1.0);
  const double w = 1.0 - std::abs(t);
  if (t < 0) cairo_set_source_rgb(cr, 0.23 + 0.77 * w, 0.30 + 0.70 * w, 0.75 + 0.25 * w);
  else cairo_set_source_rgb(cr, 0.71 + 0.29 * w, 0.02 + 0.98 * w, 0.15 + 0.85 * w);
}

double niceStep(double span, int ticks) {
  const double raw = span / ticks, power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double step : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (step * power >= raw) return step * power;
  return 10.0 * power;
}

// The histogram in `box` (the axes' labels inside it): bars of the share of points per bin.
void drawHistogram(cairo_t* cr, const DeviationHistogram& histogram, const Box& box, double font, const std::string& title) {
  std::size_t total = 0, largest = 0;
  for (std::size_t count : histogram.counts) total += count, largest = std::max(largest, count);
  const double topShare = total ? 100.0 * double(largest) / double(total) : 1.0;
  const double shareStep = niceStep(std::max(topShare, 1e-3), 4), shareTop = shareStep * std::ceil(topShare / shareStep);
  const Box plot{box.x + 5.0 * font, box.y + 2.2 * font, box.width - 6.0 * font, box.height - 5.4 * font};
  const auto xOf = [&](double mm) { return plot.x + (mm - histogram.lowMm) / (histogram.highMm() - histogram.lowMm) * plot.width; };
  const auto yOf = [&](double share) { return plot.y + plot.height * (1.0 - share / shareTop); };

  setFont(cr, font, true);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, box.x + box.width / 2.0, box.y + font, title, 0.5);
  cairo_set_line_width(cr, font * 0.06);
  const double range = histogram.highMm();
  for (std::size_t i = 0; i < histogram.counts.size(); ++i) {
    const double low = histogram.lowMm + histogram.binMm * double(i), share = total ? 100.0 * double(histogram.counts[i]) / double(total) : 0.0;
    if (share <= 0.0) continue;
    cairo_rectangle(cr, xOf(low), yOf(share), xOf(low + histogram.binMm) - xOf(low), yOf(0) - yOf(share));
    setDivergingColour(cr, (low + histogram.binMm / 2.0) / range);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    cairo_stroke(cr);
  }
  // Axes, ticks and their numbers.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, font * 0.08);
  cairo_move_to(cr, plot.x, plot.y);
  cairo_line_to(cr, plot.x, plot.y + plot.height);
  cairo_line_to(cr, plot.x + plot.width, plot.y + plot.height);
  cairo_stroke(cr);
  setFont(cr, font * 0.85);
  const double mmStep = niceStep(2.0 * range, 8);
  for (double mm = -std::floor(range / mmStep) * mmStep; mm <= range * (1 + 1e-9); mm += mmStep) {
    const double x = xOf(mm);
    cairo_move_to(cr, x, plot.y + plot.height);
    cairo_line_to(cr, x, plot.y + plot.height + 0.4 * font);
    cairo_stroke(cr);
    text(cr, x, plot.y + plot.height + 1.4 * font, fmt::format("{:g}", std::abs(mm) < 1e-12 ? 0.0 : mm), 0.5);
  }
  for (double share = 0.0; share <= shareTop * (1 + 1e-9); share += shareStep) {
    const double y = yOf(share);
    cairo_move_to(cr, plot.x - 0.4 * font, y);
    cairo_line_to(cr, plot.x, y);
    cairo_stroke(cr);
    text(cr, plot.x - 0.6 * font, y + 0.3 * font, fmt::format("{:g}", share), 1.0);
  }
  // The zero line: where A lies on B.
  cairo_set_dash(cr, std::array<double, 2>{0.3 * font, 0.3 * font}.data(), 2, 0);
  cairo_move_to(cr, xOf(0.0), plot.y);
  cairo_line_to(cr, xOf(0.0), plot.y + plot.height);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  setFont(cr, font);
  text(cr, plot.x + plot.width / 2.0, box.y + box.height - 0.3 * font,
       fmt::format("signed deviation, A to B (mm; the end bins hold the points beyond ±{:g})", range), 0.5);
  cairo_save(cr);
  cairo_move_to(cr, box.x + 1.2 * font, plot.y + plot.height / 2.0);
  cairo_rotate(cr, -M_PI / 2.0);
  cairo_rel_move_to(cr, -textWidth(cr, "points (%)") / 2.0, 0);
  cairo_show_text(cr, "points (%)");
  cairo_restore(cr);
}

void finish(cairo_t* cr, cairo_surface_t* surface, const std::filesystem::path& file) {
  const cairo_status_t drawing = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_finish(surface);
  const cairo_status_t writing = cairo_surface_status(surface);
  if (drawing != CAIRO_STATUS_SUCCESS || writing != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    throw FileError(file, std::string("cannot draw the comparison: ") + cairo_status_to_string(drawing != CAIRO_STATUS_SUCCESS ? drawing : writing));
  }
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// A picture from a PNG file scaled into `box`, keeping its shape; a frame where it cannot be read.
void drawPicture(cairo_t* cr, const std::filesystem::path& file, const Box& box) {
  cairo_surface_t* image = cairo_image_surface_create_from_png(file.c_str());
  if (cairo_surface_status(image) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(image);
    throw FileError(file, "cannot read the colour map picture");
  }
  const double w = cairo_image_surface_get_width(image), h = cairo_image_surface_get_height(image);
  const double scale = std::min(box.width / w, box.height / h);
  cairo_save(cr);
  cairo_translate(cr, box.x + (box.width - w * scale) / 2.0, box.y + (box.height - h * scale) / 2.0);
  cairo_scale(cr, scale, scale);
  cairo_set_source_surface(cr, image, 0, 0);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(image);
}

// The alignment block: its method, RMS and the transform taking A onto B.
void drawAlignment(cairo_t* cr, const SurfaceComparison& c, double& y) {
  setFont(cr, 3.2, true);
  text(cr, kMarginMm, y, "Alignment");
  setFont(cr, 3.0);
  y += 4.8;
  std::string how = fmt::format("{}: ", alignmentMethodName(c.method));
  if (c.method == AlignmentMethod::None) how += "A measured where it lies";
  else how += fmt::format("RMS {} mm after {} iterations; A rotated {:.3f}° and moved {:.3f} mm onto B", millimetres(c.alignmentRmsMm), c.iterations,
                          c.motion.angleDegrees(), c.motion.translation.norm());
  if (c.landmarkRmsMm) how += fmt::format("; landmarks {} mm RMS", millimetres(*c.landmarkRmsMm));
  text(cr, kMarginMm, y, how);
  setFont(cr, 2.8, false, kMonospace);
  const Eigen::Matrix4d m = c.motion.matrix();
  for (int r = 0; r < 3; ++r) {
    y += 4.0;
    text(cr, kMarginMm + 4.0, y, fmt::format("{:10.6f} {:10.6f} {:10.6f} {:10.4f}", m(r, 0), m(r, 1), m(r, 2), m(r, 3)));
  }
}

void drawPage(cairo_t* cr, const ComparisonPage& page) {
  const SurfaceComparison& c = *page.comparison;
  const DeviationStatistics& s = c.statistics;
  double y = kMarginMm + 5.0;
  cairo_set_source_rgb(cr, 0, 0, 0);
  setFont(cr, 5.0, true);
  text(cr, kMarginMm, y, page.title);
  setFont(cr, 3.0);
  y += 7.0;
  text(cr, kMarginMm, y, "A: " + page.aLabel);
  y += 4.5;
  text(cr, kMarginMm, y, "B: " + page.bLabel);
  for (const std::string& note : page.notes) {
    y += 4.5;
    text(cr, kMarginMm, y, note);
  }
  y += 6.5;
  if (page.showAlignment) drawAlignment(cr, c, y);
  y += 7.0;
  setFont(cr, 3.2, true);
  text(cr, kMarginMm, y, fmt::format("Deviation of A's points from B (mm): {} of its {} points{}", s.count, c.pointsOfA,
                                     c.pointsAfterThinning < c.pointsOfA ? fmt::format(" ({} after thinning)", c.pointsAfterThinning) : ""));
  y += 5.0;
  const char* columns[] = {"", "min", "max", "mean", "sd", "rms", "p50", "p90", "p95", "p99"};
  const double columnWidth = (kPageWidthMm - 2.0 * kMarginMm - 20.0) / 9.0;
  setFont(cr, 2.9, true);
  for (int k = 1; k < 10; ++k) text(cr, kMarginMm + 20.0 + columnWidth * k, y, columns[k], 1.0);
  const auto row = [&](const char* name, const DeviationSummary& d, bool withMin) {
    y += 4.5;
    setFont(cr, 2.9, true);
    text(cr, kMarginMm, y, name);
    setFont(cr, 2.9);
    const double values[] = {d.min, d.max, d.mean, d.sd, d.rms, d.p50, d.p90, d.p95, d.p99};
    for (int k = 0; k < 9; ++k) text(cr, kMarginMm + 20.0 + columnWidth * (k + 1), y, k == 0 && !withMin ? "" : millimetres(values[k]), 1.0);
  };
  row("signed", s.signedMm, true);
  row("unsigned", s.unsignedMm, false);
  y += 5.5;
  setFont(cr, 2.9);
  text(cr, kMarginMm, y,
       fmt::format("within ±0.5 mm: {:.1f} %    within ±1 mm: {:.1f} %    within ±2 mm: {:.1f} %    mean ± sd: {} ± {} mm", 100.0 * s.shareWithin05,
                   100.0 * s.shareWithin1, 100.0 * s.shareWithin2, millimetres(s.signedMm.mean), millimetres(s.signedMm.sd)));
  y += 4.0;
  drawHistogram(cr, c.histogram, {kMarginMm, y, kPageWidthMm - 2.0 * kMarginMm, 72.0}, 3.0, "Histogram of the signed deviations");
  y += 76.0;
  if (page.views.empty()) return;
  setFont(cr, 3.2, true);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, kMarginMm, y, "Signed deviation on A (red: A outside B, blue: inside)");
  y += 2.0;
  const double cellWidth = (kPageWidthMm - 2.0 * kMarginMm) / 3.0;
  const double cellHeight = std::min(cellWidth * 0.75, (kPageHeightMm - kMarginMm - y) / 2.0);
  for (std::size_t i = 0; i < page.views.size() && i < 6; ++i)
    drawPicture(cr, page.views[i], {kMarginMm + cellWidth * double(i % 3), y + cellHeight * double(i / 3), cellWidth - 1.0, cellHeight - 1.0});
}

}  // namespace

void writeHistogramPng(const std::filesystem::path& file, const DeviationHistogram& histogram, const std::string& title, int width, int height) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  drawHistogram(cr, histogram, {0.0, 0.0, double(width), double(height)}, height / 32.0, title);
  std::string bytes;
  const cairo_status_t drawing = cairo_status(cr);
  cairo_destroy(cr);
  const cairo_status_t writing = cairo_surface_write_to_png_stream(surface, appendBytes, &bytes);
  cairo_surface_destroy(surface);
  if (drawing != CAIRO_STATUS_SUCCESS || writing != CAIRO_STATUS_SUCCESS)
    throw FileError(file, std::string("cannot draw the histogram: ") + cairo_status_to_string(drawing != CAIRO_STATUS_SUCCESS ? drawing : writing));
  writeFileAtomically(file, bytes);
}

void writeComparisonPdf(const std::filesystem::path& file, const std::vector<ComparisonPage>& pages) {
  std::string bytes;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(appendBytes, &bytes, kPageWidthMm * kPointsPerMm, kPageHeightMm * kPointsPerMm);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, "Deviation analysis");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "Calvaria");
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, kPointsPerMm, kPointsPerMm);
  for (const ComparisonPage& page : pages) {
    drawPage(cr, page);
    cairo_show_page(cr);
  }
  finish(cr, surface, file);
  cairo_surface_destroy(surface);
  writeFileAtomically(file, bytes);
}

}  // namespace calvaria
