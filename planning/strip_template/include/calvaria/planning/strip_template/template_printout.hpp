#pragma once
// The strip template's flat pattern printed at true size (template paper, figure 2e): a PDF on A4 or
// Letter, tiled over several sheets when the pattern is larger, and one SVG sheet of the whole
// pattern, both drawn with cairo in mm. Each sheet carries a 100 mm scale bar to check the printer,
// the cut-here outline, the strips' lines and ids, the ends where the border is marked, the
// positioning distances, and the plan's id and date. The date is the plan's, also as the PDF's
// creation date, so that printing a plan again gives the same bytes.

#include <filesystem>
#include <string>
#include <vector>

#include "calvaria/planning/strip_template/paper_size.hpp"
#include "calvaria/planning/strip_template/template_positioning.hpp"
#include "calvaria/planning/strip_template/template_unfolding.hpp"

namespace calvaria {

struct TemplatePrintout {
  std::string planId, planDate;  // the date as ISO 8601 (YYYY-MM-DD)
  std::string segmentName;
  double stripWidthMm = 0.0;
  std::vector<StripEnd> ends;
  std::vector<PositioningDistance> distances;
  PaperSize paper = PaperSize::A4;
};

struct PrintoutSheets {
  int columns = 1, rows = 1;  // the PDF's tiling of the pattern
  int pages() const { return columns * rows; }
};

inline constexpr double kScaleBarMm = 100.0;
inline constexpr double kTileOverlapMm = 10.0;  // neighbouring sheets repeat this much of the pattern

// Writes both files atomically (neither is left half-written). Throws Error for a plan date that is
// not YYYY-MM-DD, or a file that cannot be written.
PrintoutSheets writeTemplatePrintout(const FlatPattern& pattern, const TemplatePrintout& printout, const std::filesystem::path& pdfFile,
                                     const std::filesystem::path& svgFile);

}  // namespace calvaria
