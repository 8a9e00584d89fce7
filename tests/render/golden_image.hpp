#pragma once
// Golden-image comparison for the render tests. The expected pictures live in tests/render/expected/;
// when a picture differs (or has no golden yet) the test fails and writes the actual picture and a
// diff (differing pixels in magenta over a dimmed copy) to CALVARIA_RENDER_ACTUAL_DIR, from where
// scripts/accept-goldens.sh copies them over after a person has looked at them.
//
// Debian 12's lavapipe (Mesa 22.3.6) renders byte-identically across runs, processes and thread
// counts, so pictures from the driver named in expected/driver.txt must match exactly. Another driver
// may differ by rounding: there up to 0.5 % of the pixels may differ, each by at most 8 of 255 per
// channel.

#include <string>

#include "calvaria/renderer/rgba_image.hpp"

namespace calvaria::testing {

struct GoldenComparison {
  bool matches = false;
  std::string message;  // what differed and where the pictures were written
};

GoldenComparison compareWithGolden(const render::RgbaImage& actual, const std::string& name, const std::string& driver);

}  // namespace calvaria::testing
