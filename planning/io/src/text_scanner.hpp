#pragma once
// Internal: a fast cursor over text files (ASCII STL, OBJ, PLY headers) that knows its line number, so
// that parse errors can say where they are.

#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>

#include "calvaria/planning/common/error.hpp"

namespace calvaria::detail {

class TextScanner {
 public:
  TextScanner(std::string_view text, const std::filesystem::path& name, std::size_t firstLine = 1)
      : text_(text), name_(name), line_(firstLine) {}

  bool atEnd() {
    skipSpace();
    return pos_ >= text_.size();
  }

  // Skips spaces, tabs and newlines (counting lines).
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  // Skips spaces and tabs only.
  void skipBlanks() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
  }

  bool atEndOfLine() {
    skipBlanks();
    return pos_ >= text_.size() || text_[pos_] == '\n';
  }

  // The next whitespace-delimited word (may be empty at the end of the text).
  std::string_view word() {
    skipSpace();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  // The next word on the current line, empty at the end of the line.
  std::string_view wordOnLine() {
    skipBlanks();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }

  void expect(std::string_view keyword) {
    const std::string_view got = word();
    if (got != keyword) fail("expected '" + std::string(keyword) + "', found " + describe(got));
  }

  double number(std::string_view what) {
    const std::string_view token = word();
    return toNumber(token, what);
  }

  double toNumber(std::string_view token, std::string_view what) const {
    double value = 0.0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;  // from_chars does not take a leading '+'
    const auto [end, ec] = std::from_chars(first, last, value);
    if (token.empty() || ec == std::errc::invalid_argument || end != last) {
      // from_chars rejects "nan"/"inf" spellings with signs in some forms; name them clearly.
      fail("expected " + std::string(what) + ", found " + describe(token));
    }
    if (ec == std::errc::result_out_of_range || !std::isfinite(value))
      fail(std::string(what) + " is not a finite number: " + std::string(token));
    return value;
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw FileError(name_, "line " + std::to_string(line_) + ": " + problem);
  }

  static std::string describe(std::string_view token) {
    if (token.empty()) return "nothing";
    return "'" + std::string(token.substr(0, 40)) + "'";
  }

  std::size_t line() const { return line_; }
  std::size_t position() const { return pos_; }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

  std::string_view text_;
  const std::filesystem::path& name_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

}  // namespace calvaria::detail
