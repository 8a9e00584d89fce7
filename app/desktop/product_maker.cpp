#include "product_maker.hpp"

#include <fmt/format.h>

#include <cmath>
#include <exception>

#include "calvaria/planning/plan/plan_run.hpp"

namespace calvaria::app {

ProductMaker::~ProductMaker() {
  if (worker_.joinable()) worker_.join();  // a run half done would leave no report: let it finish
}

bool ProductMaker::start(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& folder) {
  {
    const std::lock_guard lock(mutex_);
    if (running_) return false;
    running_ = true;
    status_ = "making products";
  }
  if (worker_.joinable()) worker_.join();
  worker_ = std::thread([this, plan, planFile, folder] {
    std::string outcome;
    try {
      RunOptions options;
      options.progress = [this](const std::string& product, double fraction) {
        const std::lock_guard lock(mutex_);
        status_ = fmt::format("making {} ({:.0f} %)", product, 100.0 * fraction);
      };
      const RunResult result = runPlan(plan, planFile, folder, options);
      outcome = fmt::format("made {} files in {}", result.files.size(), folder.string());
    } catch (const std::exception& error) {
      outcome = fmt::format("products not made: {}", error.what());
    }
    const std::lock_guard lock(mutex_);
    status_ = outcome;
    running_ = false;
  });
  return true;
}

bool ProductMaker::running() const {
  const std::lock_guard lock(mutex_);
  return running_;
}

std::string ProductMaker::status() const {
  const std::lock_guard lock(mutex_);
  return status_;
}

std::filesystem::path productsFolderOf(const std::filesystem::path& planFile) {
  std::string stem = planFile.filename().string();
  for (const std::string suffix : {".json", ".plan"})
    if (stem.size() > suffix.size() && stem.ends_with(suffix)) stem.resize(stem.size() - suffix.size());
  return planFile.parent_path() / (stem + ".products");
}

}  // namespace calvaria::app
