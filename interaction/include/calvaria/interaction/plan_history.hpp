#pragma once
// Every change to a plan is one step of its history: unlimited undo and redo, a drag as one step
// however many frames it updates, and each step saved at once to a sibling autosave file, so that a
// crash loses nothing and reopening can offer to recover it.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/plan/plan.hpp"

namespace calvaria::interaction {

using PlanEdit = std::function<void(Plan&)>;

class PlanHistory {
 public:
  // `autosaveFile` empty: no autosave.
  explicit PlanHistory(Plan initial, std::filesystem::path autosaveFile = {});

  const Plan& plan() const { return live_ ? *live_ : steps_[current_].plan; }
  // Changes with every edit, undo, redo and live update: what shows the plan redraws on a change.
  std::uint64_t revision() const { return revision_; }

  // One step named `what`: `edit` changes a copy of the plan, which becomes current.
  void apply(const std::string& what, const PlanEdit& edit);

  // A drag: begin, any number of updates (each applied to the plan as it was at begin, so that a
  // drag never accumulates rounding), then commit as one step or cancel.
  void begin(const std::string& what);
  void update(const PlanEdit& edit);
  void commit();
  void cancel();
  bool dragging() const { return live_.has_value(); }

  bool canUndo() const { return !live_ && current_ > 0; }
  bool canRedo() const { return !live_ && current_ + 1 < steps_.size(); }
  bool undo();
  bool redo();

  // Why the last autosave failed (empty when it worked): the session goes on unsaved.
  const std::string& autosaveProblem() const { return autosaveProblem_; }

  // The steps' names, oldest first ("opened" is the first), and which one is current.
  std::vector<std::string> stepNames() const;
  std::size_t currentStep() const { return current_; }

 private:
  struct Step {
    std::string what;
    Plan plan;
  };
  void changed();

  std::vector<Step> steps_;
  std::size_t current_ = 0;
  std::optional<Plan> live_;  // the plan while a drag runs
  std::string liveWhat_;
  std::filesystem::path autosaveFile_;
  std::string autosaveProblem_;
  std::uint64_t revision_ = 1;
};

// Where a plan's autosave lives: beside it, "case.plan.json" → "case.plan.json.autosave".
std::filesystem::path autosavePath(const std::filesystem::path& planFile);

// The autosaved plan when there is one that reads and differs from the plan file (a session ended
// without saving); nullopt otherwise.
std::optional<Plan> recoverableAutosave(const std::filesystem::path& planFile);

}  // namespace calvaria::interaction
