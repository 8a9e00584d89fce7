// Picking through the scene index on the bundled CT skull (300,000 triangles, as the demo meshes it)
// and at 1,000,000 triangles: latency of one ray pick (median and 99th percentile of 20,000 rays
// from cameras around the head, each aimed at a random point of the skull's box), the same with a
// layer mask that makes the ray pass a see-through template, the nearest surface point, and moving
// one bone segment (its instance transform and the top-level rebuild) in a scene of 20 objects; and
// the same through the tools: a click of the cutting-plane tool (pick, and every third click a new
// plane entity as an undo step) and one drag frame of the move-segment tool (the plan's pose, the
// index's instance, the displacement read-out).
//   build/release/bench/pick_bench [RAYS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <vector>

#include "calvaria/interaction/cutting_plane_tool.hpp"
#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/planning/spatial/scene_index.hpp"
#include "ct_skull.hpp"

namespace {

using namespace calvaria;
using Clock = std::chrono::steady_clock;

int rays = 20000;

struct Latency {
  double median = 0.0, p99 = 0.0;  // µs
};

template <typename Query>
Latency measure(int count, Query&& query) {
  std::vector<double> micros;
  micros.reserve(count);
  for (int k = 0; k < count; ++k) {
    const auto start = Clock::now();
    query(k);
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::sort(micros.begin(), micros.end());
  return {micros[micros.size() / 2], micros[std::min(micros.size() - 1, micros.size() * 99 / 100)]};
}

void row(const char* name, const Latency& latency) {
  std::printf("  %-44s median %8.2f µs   p99 %8.2f µs\n", name, latency.median, latency.p99);
}

void benchmarkMesh(const char* name, const TriMesh& skull) {
  std::printf("%s (%lld triangles)\n", name, static_cast<long long>(skull.F.rows()));
  const auto start = Clock::now();
  auto surface = std::make_shared<const SurfaceIndex>(skull);
  std::printf("  %-44s %8.1f ms\n", "BVH build", std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  const BoundingBox box = boundingBox(skull);
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  const double reach = (box.max - box.min).norm();

  SceneIndex index;
  index.addMesh(1, surface, layer::kBone);
  // A see-through template over the whole skull (the same surface, a little larger would do: the
  // same one, moved out by 2 mm, is in front of the bone for about half the rays).
  Eigen::Isometry3d outward = Eigen::Isometry3d::Identity();
  outward.translate(Eigen::Vector3d(0.0, -2.0, 0.0));
  index.addMesh(2, surface, layer::kTemplate, outward);
  // 18 more small objects (segments, markers' handles), as a plan shows.
  for (ObjectId id = 3; id <= 20; ++id) {
    Eigen::Isometry3d placed = Eigen::Isometry3d::Identity();
    placed.translate(Eigen::Vector3d(0.0, 0.0, 400.0 + 10.0 * double(id)));
    index.addMesh(id, surface, layer::kBone, placed);
  }

  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), inBox(0.0, 1.0);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cameraRays(rays);
  for (auto& [origin, direction] : cameraRays) {
    Eigen::Vector3d around(unit(random), unit(random), unit(random));
    around.z() = std::abs(around.z()) * 0.5;  // cameras above and around, as a surgeon looks
    origin = centre + reach * around.normalized();
    const Eigen::Vector3d target = box.min + (box.max - box.min).cwiseProduct(Eigen::Vector3d(inBox(random), inBox(random), inBox(random)));
    direction = target - origin;
  }
  int hits = 0;
  row("pick (every layer)", measure(rays, [&](int k) { hits += index.pick(cameraRays[k].first, cameraRays[k].second).has_value(); }));
  std::printf("  %-44s %8.1f %%\n", "rays that hit", 100.0 * hits / rays);
  row("pick bone through the template (layer mask)",
      measure(rays, [&](int k) { (void)index.pick(cameraRays[k].first, cameraRays[k].second, layer::kBone); }));
  row("closest surface point (within 20 mm)", measure(rays / 10, [&](int k) {
        (void)index.closestPoint(cameraRays[k].first + 0.5 * cameraRays[k].second, layer::kBone, 20.0);
      }));
  row("move one segment (pose + top-level rebuild)", measure(rays / 10, [&](int k) {
        Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
        moved.translate(Eigen::Vector3d(0.01 * k, 0.0, 430.0));
        moved.rotate(Eigen::AngleAxisd(0.001 * k, Eigen::Vector3d::UnitZ()));
        index.setPose(3, moved);
      }));

  // Through the tool layer, on a plan with the skull as a bone segment.
  Plan plan;
  plan.id = "bench";
  plan.date = "2026-12-13";
  BoneSegmentEntity segment;
  segment.id = "bone-segment-1";
  segment.osteotomy = "cut";
  plan.entities.push_back(segment);
  std::optional<interaction::PlanHistory> history(plan);
  std::optional<interaction::ToolContext> context(interaction::ToolContext{*history, index, {{1, "bone-segment-1"}}, {}, {}, {}});
  interaction::CuttingPlaneTool planeTool;
  const auto event = [](interaction::PointerAction action, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
    interaction::PointerEvent e;
    e.action = action, e.origin = origin, e.direction = direction, e.buttons = interaction::button::kPrimary;
    return e;
  };
  // A plan grows to a few hundred steps in a session, not to thousands: a fresh history every 600
  // clicks (about 200 planes), made between two timed clicks.
  row("cutting-plane tool: click (pick, plane every 3rd)", measure(rays, [&](int k) {
        if (k % 600 == 599) context.reset(), history.emplace(plan), context.emplace(interaction::ToolContext{*history, index, {{1, "bone-segment-1"}}, {}, {}, {}});
        planeTool.handle(event(interaction::PointerAction::Press, cameraRays[k].first, cameraRays[k].second), *context);
      }));
  history.emplace(plan);
  context.emplace(interaction::ToolContext{*history, index, {{1, "bone-segment-1"}}, {}, {}, {}});
  interaction::MoveSegmentTool moveTool;
  const Eigen::Vector3d above = centre + Eigen::Vector3d(0.0, 0.0, reach), down = -Eigen::Vector3d::UnitZ();
  moveTool.handle(event(interaction::PointerAction::Press, above, down), *context);
  if (!moveTool.grabbing()) std::printf("  (the move-segment tool found no bone straight below the top of the box)\n");
  row("move-segment tool: one drag frame", measure(rays / 10, [&](int k) {
        moveTool.handle(event(interaction::PointerAction::Drag, above + Eigen::Vector3d(0.01 * (k % 1000), 0.0, 0.0), down), *context);
      }));
  moveTool.handle(event(interaction::PointerAction::Release, above, down), *context);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) rays = std::max(100, std::atoi(argv[1]));
  benchmarkMesh("CT skull as the demo meshes it", bench::ctSkull(300000));
  benchmarkMesh("CT skull, finer", bench::ctSkull(1000000));
  return 0;
}
