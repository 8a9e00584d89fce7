#include "golden_image.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calvaria/planning/io/file_io.hpp"

namespace calvaria::testing {
namespace {

const std::filesystem::path kExpected = CALVARIA_RENDER_EXPECTED_DIR;
const std::filesystem::path kActual = CALVARIA_RENDER_ACTUAL_DIR;

std::string firstLine(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

render::RgbaImage diffImage(const render::RgbaImage& a, const render::RgbaImage& b) {
  render::RgbaImage diff = a;
  for (std::size_t i = 0; i + 3 < diff.pixels.size(); i += 4) {
    const bool same = std::equal(a.pixels.begin() + i, a.pixels.begin() + i + 3, b.pixels.begin() + i);
    if (same) {
      for (int c = 0; c < 3; ++c) diff.pixels[i + c] = static_cast<std::uint8_t>(diff.pixels[i + c] / 3);
    } else {
      diff.pixels[i] = 255, diff.pixels[i + 1] = 0, diff.pixels[i + 2] = 255;
    }
    diff.pixels[i + 3] = 255;
  }
  return diff;
}

}  // namespace

GoldenComparison compareWithGolden(const render::RgbaImage& actual, const std::string& name, const std::string& driver) {
  GoldenComparison result;
  const std::filesystem::path goldenPath = kExpected / (name + ".png");
  const auto writeActual = [&](const render::RgbaImage* golden) {
    writeFileAtomically(kActual / (name + ".png"), render::encodePng(actual));
    if (golden) writeFileAtomically(kActual / (name + "_diff.png"), render::encodePng(diffImage(actual, *golden)));
    writeFileAtomically(kActual / "driver.txt", driver + "\n");
  };
  if (!std::filesystem::exists(goldenPath)) {
    writeActual(nullptr);
    result.message = "no golden " + goldenPath.string() + " yet; look at " + (kActual / (name + ".png")).string() +
                     " and accept it with scripts/accept-goldens.sh";
    return result;
  }
  const render::RgbaImage golden = render::decodePng(readFileBytes(goldenPath));
  if (golden.width != actual.width || golden.height != actual.height) {
    writeActual(nullptr);
    result.message = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " differs from the golden's " +
                     std::to_string(golden.width) + "x" + std::to_string(golden.height);
    return result;
  }
  const bool sameDriver = firstLine(kExpected / "driver.txt") == driver;
  std::size_t differing = 0;
  int largest = 0;
  for (std::size_t i = 0; i < actual.pixels.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(actual.pixels[i + c]) - int(golden.pixels[i + c])));
    if (worst > 0) ++differing;
    largest = std::max(largest, worst);
  }
  const std::size_t pixels = actual.pixels.size() / 4;
  result.matches = sameDriver ? differing == 0 : (largest <= 8 && differing * 200 <= pixels);
  if (!result.matches) {
    writeActual(&golden);
    std::ostringstream message;
    message << name << ": " << differing << " of " << pixels << " pixels differ (largest by " << largest << "/255)"
            << (sameDriver ? " with the goldens' own driver, where none may" : " on another driver than the goldens'")
            << "; actual and diff in " << kActual.string();
    result.message = message.str();
  }
  return result;
}

}  // namespace calvaria::testing
