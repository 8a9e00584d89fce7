#pragma once
// A fresh, empty folder for the running test, named after it and the process, so that tests run in
// parallel never share files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace calvaria::testing {

inline std::filesystem::path freshTestFolder(const std::string& prefix) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       (prefix + "_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace calvaria::testing
