#include "calvaria/interaction/plan_history.hpp"

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"

namespace calvaria::interaction {

PlanHistory::PlanHistory(Plan initial, std::filesystem::path autosaveFile) : autosaveFile_(std::move(autosaveFile)) {
  steps_.push_back({"opened", std::move(initial)});
}

void PlanHistory::changed() {
  ++revision_;
  if (live_ || autosaveFile_.empty()) return;
  // A folder the user cannot write to must not cost the session: the work goes on, the status
  // bar says that it is not autosaved.
  try {
    savePlan(plan(), autosaveFile_);
    autosaveProblem_.clear();
  } catch (const Error& error) {
    autosaveProblem_ = error.what();
  }
}

void PlanHistory::apply(const std::string& what, const PlanEdit& edit) {
  if (live_) throw Error("plan history: '" + what + "' during the drag '" + liveWhat_ + "'");
  Plan next = steps_[current_].plan;
  edit(next);
  steps_.resize(current_ + 1);  // a new step drops what could have been redone
  steps_.push_back({what, std::move(next)});
  current_ = steps_.size() - 1;
  changed();
}

void PlanHistory::begin(const std::string& what) {
  if (live_) throw Error("plan history: '" + what + "' begun during the drag '" + liveWhat_ + "'");
  live_ = steps_[current_].plan;
  liveWhat_ = what;
}

void PlanHistory::update(const PlanEdit& edit) {
  if (!live_) throw Error("plan history: an update without a drag");
  Plan next = steps_[current_].plan;
  edit(next);
  live_ = std::move(next);
  ++revision_;
}

void PlanHistory::commit() {
  if (!live_) return;
  Plan done = std::move(*live_);
  live_.reset();
  steps_.resize(current_ + 1);
  steps_.push_back({liveWhat_, std::move(done)});
  current_ = steps_.size() - 1;
  changed();
}

void PlanHistory::cancel() {
  if (!live_) return;
  live_.reset();
  ++revision_;
}

bool PlanHistory::undo() {
  if (!canUndo()) return false;
  --current_;
  changed();
  return true;
}

bool PlanHistory::redo() {
  if (!canRedo()) return false;
  ++current_;
  changed();
  return true;
}

std::vector<std::string> PlanHistory::stepNames() const {
  std::vector<std::string> names;
  for (const Step& step : steps_) names.push_back(step.what);
  return names;
}

std::filesystem::path autosavePath(const std::filesystem::path& planFile) {
  return std::filesystem::path(planFile.string() + ".autosave");
}

std::optional<Plan> recoverableAutosave(const std::filesystem::path& planFile) {
  const std::filesystem::path autosave = autosavePath(planFile);
  if (!std::filesystem::exists(autosave)) return std::nullopt;
  try {
    std::string saved = std::filesystem::exists(planFile) ? readFileBytes(planFile) : std::string();
    Plan recovered = loadPlan(autosave);
    // Compared as canonical text: a plan saved by hand in another layout is still the same plan.
    if (!saved.empty() && formatPlan(parsePlan(saved, planFile)) == formatPlan(recovered)) return std::nullopt;
    return recovered;
  } catch (const Error&) {
    return std::nullopt;  // an autosave cut short by the crash itself, or a plan that does not read
  }
}

}  // namespace calvaria::interaction
