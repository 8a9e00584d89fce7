#pragma once
// Progress on stderr for work longer than a second, only when stderr is a terminal (never in logs,
// pipes or CI output).

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace calvaria::app {

class TerminalProgress {
 public:
  explicit TerminalProgress(std::string label)
      : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;
  ~TerminalProgress() { finish(); }

  void update(double fraction, const std::string& detail = {}) {
    if (!enabled_) return;
    const auto elapsed = std::chrono::steady_clock::now() - start_;
    if (elapsed < std::chrono::seconds(1)) return;
    const int percent = static_cast<int>(100.0 * std::min(1.0, std::max(0.0, fraction)));
    if (percent == shownPercent_ && detail == shownDetail_) return;
    shownPercent_ = percent;
    shownDetail_ = detail;
    std::fprintf(stderr, "\r%s%s%s %3d%%", label_.c_str(), detail.empty() ? "" : " ", detail.c_str(), percent);
    std::fflush(stderr);
    shown_ = true;
  }

  void finish() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  int shownPercent_ = -1;
  std::string shownDetail_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace calvaria::app
