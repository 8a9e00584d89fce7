#pragma once
// Errors the planning core reports to its users.
//
// `calvaria::Error` means "the input is wrong": a file that cannot be read, a plan that does not validate,
// an argument out of range. Its message is one line a user can act on (which file, where, what was
// expected). The CLI prints it and exits with status 2. Anything else that escapes is an internal failure.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace calvaria {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// A file that cannot be read or does not hold what its format promises.
class FileError : public Error {
 public:
  FileError(const std::filesystem::path& file, const std::string& problem)
      : Error(file.string() + ": " + problem), file_(file) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

// A plan document that does not validate; `where` is a JSON path such as `products[2].iso`.
class PlanError : public Error {
 public:
  PlanError(const std::filesystem::path& plan, const std::string& where, const std::string& problem)
      : Error(plan.string() + (where.empty() ? "" : ": " + where) + ": " + problem) {}
};

}  // namespace calvaria
