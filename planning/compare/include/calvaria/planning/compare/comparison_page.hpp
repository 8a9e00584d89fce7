#pragma once
// The deviation analysis drawn: the histogram of signed deviations with labelled axes (PNG, as paper
// 002's figure 7), and one PDF page per comparison with its figures, histogram and colour maps.

#include <filesystem>
#include <string>
#include <vector>

#include "calvaria/planning/compare/surface_comparison.hpp"

namespace calvaria {

void writeHistogramPng(const std::filesystem::path& file, const DeviationHistogram& histogram, const std::string& title,
                       int width = 1200, int height = 800);

struct ComparisonPage {
  std::string title;                           // "die B, STL vs die B, unused"
  std::string aLabel, bLabel;                  // the files
  std::vector<std::string> notes;              // lines under them (a segment's pose error)
  const SurfaceComparison* comparison = nullptr;
  std::vector<std::filesystem::path> views;    // colour-map PNGs (six views), laid out three by two
  bool showAlignment = true;                   // its method, RMS and transform (the notes may say more)
};

// A4 portrait, one page each; written atomically.
void writeComparisonPdf(const std::filesystem::path& file, const std::vector<ComparisonPage>& pages);

}  // namespace calvaria
