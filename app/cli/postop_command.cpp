#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/report_numbers.hpp"
#include "calvaria/planning/compare/comparison_page.hpp"
#include "calvaria/planning/compare/comparison_report.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/postop_matching.hpp"
#include "commands.hpp"
#include "compared_shape.hpp"
#include "deviation_views.hpp"
#include "picture.hpp"

namespace calvaria::app {
namespace {

namespace fs = std::filesystem;

struct PostopArguments {
  std::string plan, postop, output;
  std::optional<double> iso;  // a volume's threshold; none: its default
  bool noPictures = false;
};

nlohmann::ordered_json motionObject(const RigidMotion& motion) {
  return {{"transform", transformJson(motion)}, {"rotation_degrees", detail::rounded(motion.angleDegrees())}};
}

// The pose error in words: "moved 2.14 mm (1.00, -1.50, 1.20 LPS) and turned 3.00° off the plan".
std::string poseError(const SegmentOutcome& s) {
  const Eigen::Vector3d d = s.centroidShiftMm;
  return fmt::format("its centre {:.2f} mm off the plan ({:.2f}, {:.2f}, {:.2f} mm LPS), turned {:.2f}° off it", d.norm(), d.x(), d.y(), d.z(),
                     s.rotationDegrees);
}

void runPostop(const PostopArguments& arguments) {
  const Plan plan = loadPlan(arguments.plan);
  const TriMesh postop = readComparedShape(arguments.postop, arguments.iso);
  PlanEvaluation evaluation(arguments.plan);
  const auto start = std::chrono::steady_clock::now();
  PostopOutcome outcome;
  try {
    outcome = matchPostop(plan, evaluation, postop);
  } catch (const FileError&) {
    throw;
  } catch (const Error& error) {
    throw Error(arguments.plan + " against " + arguments.postop + ": " + error.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const fs::path folder = arguments.output;
  fs::create_directories(folder);
  nlohmann::ordered_json report;
  report["plan"] = arguments.plan;
  report["postop"] = arguments.postop;
  nlohmann::ordered_json base = motionObject(outcome.planToPostop);
  base["rms_mm"] = detail::rounded(outcome.baseRmsMm);
  base["iterations"] = outcome.baseIterations;
  base["points"] = outcome.basePoints;
  report["unmoved_bone"] = base;
  std::optional<PictureWriter> pictures;
  std::vector<ComparisonPage> pages;
  nlohmann::ordered_json segments = nlohmann::json::array();
  ComparisonOptions none;
  none.alignment = AlignmentMethod::None;
  for (const SegmentOutcome& s : outcome.segments) {
    nlohmann::ordered_json o;
    o["id"] = s.entityId;
    o["name"] = s.name;
    o["osteotomy"] = s.osteotomy;
    o["segment"] = s.number;
    nlohmann::ordered_json error = motionObject(s.plannedToAchieved);
    error["centroid_shift_mm"] = detail::roundedPoint(s.centroidShiftMm);
    error["centroid_distance_mm"] = detail::rounded(s.centroidShiftMm.norm());
    o["planned_to_achieved"] = error;
    o["fit_rms_mm"] = detail::rounded(s.fitRmsMm);
    o["iterations"] = s.iterations;
    o["planned_against_outcome"] = comparisonReportObject(s.plannedAgainstOutcome, none)["deviation"];
    segments.push_back(o);

    const fs::path segmentFolder = folder / "segments" / s.entityId;
    fs::create_directories(segmentFolder);
    const std::string title = (s.name.empty() ? s.entityId : s.name) + ": planned against the outcome";
    writeHistogramPng(segmentFolder / "histogram.png", s.plannedAgainstOutcome.histogram, title);
    ComparisonPage page{title, "the segment where the plan puts it (" + s.entityId + ")", arguments.postop, {}, nullptr, {}};
    page.notes = {"Achieved: " + poseError(s), fmt::format("the segment's own match: RMS {:.3f} mm after {} iterations", s.fitRmsMm, s.iterations)};
    page.showAlignment = false;
    if (!arguments.noPictures) {
      if (!pictures) pictures.emplace();
      // Drawn in the plan's frame, so that the anatomical views are the patient's.
      TriMesh inPlan = s.planned;
      const RigidMotion back = outcome.planToPostop.inverse();
      transformMesh(inPlan, back.rotation, back.translation);
      page.views = writeDeviationViews(*pictures, inPlan, s.plannedAgainstOutcome.vertexSignedMm, -s.plannedAgainstOutcome.histogram.lowMm,
                                       segmentFolder / "views");
    }
    page.comparison = &s.plannedAgainstOutcome;
    pages.push_back(std::move(page));
  }
  report["segments"] = segments;
  report["seconds"] = detail::rounded(seconds);
  writeFileAtomically(folder / "report.json", report.dump(2) + "\n");
  writeComparisonPdf(folder / "postop.pdf", pages);

  std::printf("unmoved bone     matched: RMS %.3f mm after %d iterations (%zu points)\n", outcome.baseRmsMm, outcome.baseIterations, outcome.basePoints);
  for (const SegmentOutcome& s : outcome.segments)
    std::printf("%-16s %s; planned surface %.2f ± %.2f mm from the outcome; own match RMS %.3f mm\n", (s.name.empty() ? s.entityId : s.name).c_str(),
                poseError(s).c_str(), s.plannedAgainstOutcome.statistics.unsignedMm.mean, s.plannedAgainstOutcome.statistics.unsignedMm.sd, s.fitRmsMm);
  std::printf("time             %.2f s after loading\nwritten          %s (report.json, postop.pdf, segments/)\n", seconds, folder.string().c_str());
}

}  // namespace

void addPostopCommand(CLI::App& app) {
  auto* command = app.add_subcommand("postop", "Match the post-operative skull to the plan, segment by segment");
  command->footer(
      "The post-operative skull (a CT or a mask, meshed at a threshold, or a mesh) is matched to the bone\n"
      "the plan leaves where it is; then each bone segment the plan moves is matched on its own by ICP from\n"
      "where the plan puts it. Reports per segment how far from its planned pose it is (its centre's shift\n"
      "and the rotation), how far the planned segment lies from the outcome (a colour map and a histogram),\n"
      "in report.json, postop.pdf and segments/ID/. Example:\n"
      "  calvaria postop case.plan.json postop_ct/ --out postop_check");
  static PostopArguments arguments;
  command->add_option("PLAN", arguments.plan, "the plan (.json) whose osteotomies moved the segments")->required();
  command->add_option("POSTOP", arguments.postop, "the post-operative skull: a DICOM folder, a volume, or a mesh")->required();
  command->add_option("--out", arguments.output, "folder for the report and the pictures")->required();
  command->add_option("--iso", arguments.iso, "threshold for a volume (default 300 HU for a CT, 0.5 for a mask)");
  command->add_flag("--no-pictures", arguments.noPictures, "skip the colour maps (no GPU or lavapipe needed)");
  command->callback([] { runPostop(arguments); });
}

}  // namespace calvaria::app
