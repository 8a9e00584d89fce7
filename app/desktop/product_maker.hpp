#pragma once
// The panel's "make products" button: `calvaria run` of the plan as it is now, in a background
// thread, so that the window keeps drawing while an implant is designed or a skull is cut. One run
// at a time; its progress and outcome are one line for the panel.

#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "calvaria/planning/plan/plan.hpp"

namespace calvaria::app {

class ProductMaker {
 public:
  ProductMaker() = default;
  ~ProductMaker();
  ProductMaker(const ProductMaker&) = delete;
  ProductMaker& operator=(const ProductMaker&) = delete;

  // Starts making every product of `plan` into `folder` (false while a run is still going).
  bool start(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& folder);
  bool running() const;
  // "making implant (40 %)", "made 7 files in /case/products", or the run's error.
  std::string status() const;

 private:
  mutable std::mutex mutex_;
  std::string status_;
  bool running_ = false;
  std::thread worker_;
};

// Where the viewer puts a plan's products: beside the plan, "case.plan.json" → "case.products".
std::filesystem::path productsFolderOf(const std::filesystem::path& planFile);

}  // namespace calvaria::app
