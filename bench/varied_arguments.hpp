#pragma once
// The varied-defect benches' command line, `--set varied [COUNT] [WORD] [--keep FOLDER]`, and the
// median their tables report.

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace calvaria::bench {

struct VariedArguments {
  int count = 48;                               // cases
  std::string only;                             // a word of the cases' labels
  std::optional<std::filesystem::path> keep;    // where to write each case's meshes (created)
};

inline VariedArguments variedArguments(int argc, char** argv) {
  VariedArguments arguments;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--keep" && i + 1 < argc) {
      arguments.keep = argv[++i];
      std::filesystem::create_directories(*arguments.keep);
    } else if (!arg.empty() && std::all_of(arg.begin(), arg.end(), ::isdigit)) {
      arguments.count = std::stoi(arg);
    } else {
      arguments.only = arg;
    }
  }
  return arguments;
}

inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace calvaria::bench
