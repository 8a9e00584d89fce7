// What an edit costs the editing session on the bundled template plan (the skull cut by three
// planes into segments, two strip templates on the moved frontal and occipital bone): the session's
// scene brought up to the plan after each edit, as the viewer and the headset do every frame. A
// segment moved one step (the plan's evaluation names the segments again and reuses the cut and the
// templates), a strip template's width changed (that template laid out again), and a cutting plane
// tilted (the bone cut again, the templates laid out again). Median and 90th percentile.
//   build/release/bench/editing_session_bench [STEPS] [move|widen|tilt]   (one kind of edit alone)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/planning/plan/plan_file.hpp"

namespace {

using namespace calvaria;
using Clock = std::chrono::steady_clock;

struct Latency {
  double median = 0.0, p90 = 0.0;  // ms
};

template <typename Edit>
Latency measure(int steps, interaction::EditingSession& session, Edit&& edit) {
  std::vector<double> millis;
  for (int k = 0; k < steps; ++k) {
    const auto start = Clock::now();
    edit(k);
    session.scene();
    millis.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(millis.begin(), millis.end());
  return {millis[millis.size() / 2], millis[millis.size() * 9 / 10]};
}

template <typename T>
T& entityOf(Plan& plan, const std::string& id) {
  return *interaction::entityNamed<T>(plan, id);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::max(10, std::atoi(argv[1])) : 100;
  const std::string only = argc > 2 ? argv[2] : "";
  const auto wanted = [&](const char* kind) { return only.empty() || only == kind; };
  const std::filesystem::path planFile = std::filesystem::path(CALVARIA_ASSETS) / "plans" / "templates.plan.json";
  const auto opening = Clock::now();
  interaction::EditingSession session(planFile, loadPlan(planFile));
  session.scene();
  std::printf("opened %s: %.0f ms (reading the skull, cutting it, laying out both templates)\n", planFile.filename().c_str(),
              std::chrono::duration<double, std::milli>(Clock::now() - opening).count());

  interaction::ToolContext& context = session.toolContext();
  ObjectId frontal = 0;
  for (const auto& [object, entity] : context.entityOfObject)
    if (entity == "bone-segment-4") frontal = object;
  if (wanted("move")) {
  const Latency moved = measure(steps, session, [&](int k) {
    const Eigen::Isometry3d step(Eigen::Translation3d(0.0, k % 2 ? 1.0 : -1.0, 0.0));
    interaction::moveSegment(context, frontal, step);
  });
  std::printf("a segment moved 1 mm:          %7.2f ms median, %7.2f ms p90 (%d steps)\n", moved.median, moved.p90, steps);
  }

  const int relayouts = std::max(5, steps / 10);
  if (wanted("widen")) {
  const Latency widened = measure(relayouts, session, [&](int k) {
    session.history().apply("strip width", [&](Plan& plan) { entityOf<StripTemplateEntity>(plan, "strip-template-9").stripWidthMm = k % 2 ? 5.0 : 6.0; });
  });
  std::printf("a template's strips widened:   %7.2f ms median, %7.2f ms p90 (%d steps)\n", widened.median, widened.p90, relayouts);
  }

  if (wanted("tilt")) {
  const Latency tilted = measure(relayouts, session, [&](int k) {
    session.history().apply("tilt plane", [&](Plan& plan) {
      entityOf<CuttingPlaneEntity>(plan, "cutting-plane-3").plane.normal = Eigen::Vector3d(0.0, 1.0, k % 2 ? 0.0 : 0.02).normalized();
    });
  });
  std::printf("a cutting plane tilted 1 deg:  %7.2f ms median, %7.2f ms p90 (%d steps)\n", tilted.median, tilted.p90, relayouts);
  }
  return 0;
}
