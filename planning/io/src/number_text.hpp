#pragma once
// Internal: numbers as text in their shortest form that reads back to the same value, so text files
// round-trip exactly and never depend on the locale.

#include <charconv>
#include <string>

namespace calvaria::detail {

template <typename Number>
void appendShortest(std::string& out, Number value) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

}  // namespace calvaria::detail
