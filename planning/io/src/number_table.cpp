#include "calvaria/planning/io/number_table.hpp"

#include <charconv>
#include <optional>
#include <cmath>
#include <string>
#include <string_view>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"

namespace calvaria {
namespace {

bool isSeparator(char c) { return c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r'; }

// The numbers of one line; nullopt when a field is not a number.
std::optional<std::vector<double>> numbersOf(std::string_view line) {
  std::vector<double> numbers;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSeparator(line[i])) ++i;
    if (i == line.size()) break;
    std::size_t end = i;
    while (end < line.size() && !isSeparator(line[end])) ++end;
    double value = 0.0;
    const char* first = line.data() + i + (line[i] == '+' ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(first, line.data() + end, value);
    if (ec != std::errc() || ptr != line.data() + end) return std::nullopt;
    numbers.push_back(value);
    i = end;
  }
  return numbers;
}

}  // namespace

std::vector<std::vector<double>> readNumberTable(const std::filesystem::path& file, std::size_t columns) {
  const MappedFile mapped(file);
  const std::string_view text = mapped.bytes();
  std::vector<std::vector<double>> rows;
  std::size_t lineNumber = 0, start = 0;
  bool firstContentLine = true;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNumber;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#' || line.substr(first, 2) == "//") continue;
    auto numbers = numbersOf(line.substr(first));
    if (!numbers) {
      if (firstContentLine) {
        firstContentLine = false;
        continue;  // column names
      }
      throw FileError(file, "line " + std::to_string(lineNumber) + ": expected " + std::to_string(columns) + " numbers, found a word");
    }
    firstContentLine = false;
    if (numbers->size() < columns)
      throw FileError(file, "line " + std::to_string(lineNumber) + ": expected " + std::to_string(columns) + " numbers, found " +
                                std::to_string(numbers->size()));
    numbers->resize(columns);
    for (double value : *numbers)
      if (!std::isfinite(value)) throw FileError(file, "line " + std::to_string(lineNumber) + " has a non-finite (NaN or infinite) number");
    rows.push_back(std::move(*numbers));
  }
  return rows;
}

}  // namespace calvaria
