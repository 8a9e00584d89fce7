// The printed strip template: the PDF's pages are A4 (or Letter) in points, its 100 mm scale bar comes out of a
// 254 dpi rasterisation (pdftoppm) 1000 ± 3 px long (0.3 mm), the SVG's unit is the mm, a pattern
// wider than the paper is tiled, the plan's date is the PDF's creation date and printing again gives
// the same bytes, and a bad date leaves no file behind.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <unistd.h>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/strip_template/template_printout.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

struct Printable {
  FlatPattern pattern;
  TemplatePrintout printout;
};

// A template on a cylinder patch of the given radius (120° around, 40 mm high), two vertical strips.
Printable cylinderTemplate(double radius) {
  const double halfAngle = EIGEN_PI / 3.0;
  const TriMesh patch = testing::cylinderPatch(radius, halfAngle, 40.0);
  const auto at = [&](double degrees) {
    const double a = degrees * EIGEN_PI / 180.0;
    return Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), 20.0);
  };
  const std::array<Eigen::Vector3d, 3> main{at(-40.0), at(0.0), at(40.0)};
  const std::array<Eigen::Vector3d, 2> cross{at(-25.0), at(25.0)};
  const StripTemplate strips = makeStripTemplate(patch, main, cross);
  Printable printable{unfoldTemplate(strips), {}};
  TemplatePrintout& printout = printable.printout;
  printout.planId = "test-plan";
  printout.planDate = "2026-12-13";
  printout.segmentName = "Cylinder patch";
  printout.stripWidthMm = strips.stripWidthMm;
  printout.ends = stripEnds(strips, printable.pattern);
  const std::array<NamedPoint, 1> references{NamedPoint{"axis top", Eigen::Vector3d(0.0, 0.0, 40.0)}};
  printout.distances = positioningDistances(printout.ends, references);
  return printable;
}

std::string fileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

fs::path freshFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("calvaria_printout_" + name + "_" + std::to_string(::getpid()));
  if (!::testing::Test::HasFailure()) fs::remove_all(folder);  // kept to look at when a check fails
  fs::create_directories(folder);
  return folder;
}

// The longest run of dark pixels on one row of a binary PGM, among rows [fromRow, toRow).
int longestDarkRun(const fs::path& pgm, int fromRow, int toRow) {
  std::ifstream in(pgm, std::ios::binary);
  std::string magic;
  int width = 0, height = 0, maxValue = 0;
  in >> magic >> width >> height >> maxValue;
  in.get();
  std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  in.read(reinterpret_cast<char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()));
  int longest = 0;
  for (int y = std::max(0, fromRow); y < std::min(height, toRow); ++y) {
    int run = 0;
    for (int x = 0; x < width; ++x) {
      run = pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] < 128 ? run + 1 : 0;
      longest = std::max(longest, run);
    }
  }
  return longest;
}

TEST(TemplatePrintout, PrintsAtTrueSizeOnA4) {
  const Printable printable = cylinderTemplate(80.0);
  const fs::path folder = freshFolder("a4");
  const PrintoutSheets sheets = writeTemplatePrintout(printable.pattern, printable.printout, folder / "t.pdf", folder / "t.svg");
  EXPECT_EQ(sheets.pages(), 1);
  const std::string pdf = fileBytes(folder / "t.pdf");
  std::smatch box;
  ASSERT_TRUE(std::regex_search(pdf, box, std::regex(R"(/MediaBox \[\s*0 0 ([0-9.]+) ([0-9.]+)\s*\])")));
  EXPECT_NEAR(std::stod(box[1].str()), 210.0 / 25.4 * 72.0, 0.01);  // points
  EXPECT_NEAR(std::stod(box[2].str()), 297.0 / 25.4 * 72.0, 0.01);
  // Cairo 1.16 writes the date without the "D:" that later versions put before it.
  EXPECT_TRUE(std::regex_search(pdf, std::regex(R"(/CreationDate \((D:)?20261213000000)")));

  // 254 dpi is 10 pixels per mm; the bar is the longest dark line in the header (10–45 mm down).
  ASSERT_EQ(std::system(("pdftoppm -r 254 -gray -f 1 -l 1 '" + (folder / "t.pdf").string() + "' '" + (folder / "page").string() + "'").c_str()), 0);
  const int bar = longestDarkRun(folder / "page-1.pgm", 100, 450);
  EXPECT_NEAR(bar, 1000, 3) << "the 100 mm scale bar measures " << bar / 10.0 << " mm";

  const std::string svg = fileBytes(folder / "t.svg");
  std::smatch size;
  ASSERT_TRUE(std::regex_search(svg, size, std::regex(R"svg(width="([0-9.]+)mm" height="([0-9.]+)mm" viewBox="0 0 ([0-9.]+) ([0-9.]+)")svg")));
  EXPECT_EQ(size[1].str(), size[3].str());  // one unit of the drawing is one mm
  EXPECT_EQ(size[2].str(), size[4].str());

  // Printing the same plan again gives the same bytes: nothing comes from the clock.
  writeTemplatePrintout(printable.pattern, printable.printout, folder / "again.pdf", folder / "again.svg");
  EXPECT_EQ(fileBytes(folder / "again.pdf"), pdf);
  EXPECT_EQ(fileBytes(folder / "again.svg"), svg);
  if (!::testing::Test::HasFailure()) fs::remove_all(folder);  // kept to look at when a check fails
}

TEST(TemplatePrintout, LetterPagesAreLetterInPoints) {
  Printable printable = cylinderTemplate(80.0);
  printable.printout.paper = PaperSize::Letter;
  const fs::path folder = freshFolder("letter");
  writeTemplatePrintout(printable.pattern, printable.printout, folder / "t.pdf", folder / "t.svg");
  const std::string pdf = fileBytes(folder / "t.pdf");
  std::smatch box;
  ASSERT_TRUE(std::regex_search(pdf, box, std::regex(R"(/MediaBox \[\s*0 0 ([0-9.]+) ([0-9.]+)\s*\])")));
  EXPECT_NEAR(std::stod(box[1].str()), 612.0, 0.01);  // 8.5 x 11 in
  EXPECT_NEAR(std::stod(box[2].str()), 792.0, 0.01);
  if (!::testing::Test::HasFailure()) fs::remove_all(folder);
}

TEST(TemplatePrintout, APatternLargerThanThePaperIsTiled) {
  const Printable printable = cylinderTemplate(160.0);  // a 335 mm main strip
  ASSERT_GT(printable.pattern.bounds.sizes().x(), 300.0);
  const fs::path folder = freshFolder("tiled");
  const PrintoutSheets sheets = writeTemplatePrintout(printable.pattern, printable.printout, folder / "t.pdf", folder / "t.svg");
  EXPECT_EQ(sheets.columns, 2);
  EXPECT_EQ(sheets.rows, 1);
  const std::string pdf = fileBytes(folder / "t.pdf");
  std::ptrdiff_t pages = 0;
  const std::regex page(R"(/Type /Page\b)");
  for (std::sregex_iterator it(pdf.begin(), pdf.end(), page), end; it != end; ++it) ++pages;
  EXPECT_EQ(pages, 2);
  if (!::testing::Test::HasFailure()) fs::remove_all(folder);  // kept to look at when a check fails
}

TEST(TemplatePrintout, ABadDateWritesNothing) {
  Printable printable = cylinderTemplate(80.0);
  printable.printout.planDate = "13.12.2026";
  const fs::path folder = freshFolder("bad");
  EXPECT_THROW(writeTemplatePrintout(printable.pattern, printable.printout, folder / "t.pdf", folder / "t.svg"), Error);
  EXPECT_FALSE(fs::exists(folder / "t.pdf"));
  EXPECT_FALSE(fs::exists(folder / "t.svg"));
  if (!::testing::Test::HasFailure()) fs::remove_all(folder);  // kept to look at when a check fails
}

}  // namespace
}  // namespace calvaria
