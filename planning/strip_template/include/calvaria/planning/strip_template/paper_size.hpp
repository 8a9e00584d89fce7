#pragma once
// The paper a template is printed on.

#include <optional>
#include <string>

namespace calvaria {

enum class PaperSize { A4, Letter };

struct PaperDimensions {
  double widthMm = 0.0, heightMm = 0.0;  // portrait
};

PaperDimensions paperDimensions(PaperSize paper);
const char* paperSizeName(PaperSize paper);  // "a4", "letter"
std::optional<PaperSize> paperSizeNamed(const std::string& name);

}  // namespace calvaria
