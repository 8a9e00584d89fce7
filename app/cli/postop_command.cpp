#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <tuple>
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
  std::string plan, postop, output, products, implant, plate, landmarks;
  std::optional<double> iso, implantIso, plateIso;  // a volume's threshold; none: its default
  bool noPictures = false;
};

nlohmann::ordered_json motionObject(const RigidMotion& motion) {
  return {{"transform", transformJson(motion)}, {"rotation_degrees", detail::rounded(motion.angleDegrees())}};
}

// The pose error in words: "its centre 2.14 mm off the plan (1.00, -1.50, 1.20 mm LPS), turned 3.00° off it".
std::string poseError(const PieceOutcome& s) {
  if (!s.poseFound) return "its pose not found: give its own surface on the post-operative scan";
  const Eigen::Vector3d d = s.centroidShiftMm;
  return fmt::format("its centre {:.2f} mm off the plan ({:.2f}, {:.2f}, {:.2f} mm LPS), turned {:.2f}° off it", d.norm(), d.x(), d.y(), d.z(),
                     s.rotationDegrees);
}

std::string measuredAgainst(const PieceOutcome& s) { return s.measuredAgainstOwnSurface ? "its own surface" : "the post-operative skull"; }

// A moved segment's or a device's entry in report.json.
nlohmann::ordered_json pieceObject(const PieceOutcome& s) {
  nlohmann::ordered_json o;
  o["id"] = s.id;
  o["name"] = s.name;
  if (s.device) {
    o["kind"] = deviceKindName(*s.device);
  } else {
    o["osteotomy"] = s.osteotomy;
    o["segment"] = s.number;
  }
  if (s.poseFound) {
    nlohmann::ordered_json error = motionObject(s.plannedToAchieved);
    error["centroid_shift_mm"] = detail::roundedPoint(s.centroidShiftMm);
    error["centroid_distance_mm"] = detail::rounded(s.centroidShiftMm.norm());
    o["planned_to_achieved"] = error;
    o["fit_rms_mm"] = detail::rounded(s.fitRmsMm);
    o["iterations"] = s.iterations;
  } else {
    o["planned_to_achieved"] = nullptr;
  }
  ComparisonOptions none;
  none.alignment = AlignmentMethod::None;
  o["measured_against"] = measuredAgainst(s);
  o["planned_against_outcome"] = comparisonReportObject(s.plannedAgainstOutcome, none)["deviation"];
  return o;
}

// A piece's page of postop.pdf, with its histogram and (unless `pictures` is null) its colour maps
// in `folder`.
ComparisonPage piecePage(const PieceOutcome& s, const PostopOutcome& outcome, const std::string& postopName, const fs::path& folder,
                         std::optional<PictureWriter>* pictures) {
  fs::create_directories(folder);
  const std::string title = s.label() + ": planned against the outcome";
  writeHistogramPng(folder / "histogram.png", s.plannedAgainstOutcome.histogram, title);
  const std::string what = s.device ? std::string("the ") + deviceKindName(*s.device) + " where the plan puts it (" + s.id + ")"
                                    : "the segment where the plan puts it (" + s.id + ")";
  ComparisonPage page{title, what, s.measuredAgainstOwnSurface ? "its own surface on " + postopName : postopName, {}, nullptr, {}};
  page.notes = {"Achieved: " + poseError(s)};
  if (s.poseFound) page.notes.push_back(fmt::format("its own match: RMS {:.3f} mm after {} iterations", s.fitRmsMm, s.iterations));
  page.showAlignment = false;
  if (pictures) {
    if (!*pictures) pictures->emplace();
    // Drawn in the plan's frame, so that the anatomical views are the patient's.
    TriMesh inPlan = s.planned;
    const RigidMotion back = outcome.planToPostop.inverse();
    transformMesh(inPlan, back.rotation, back.translation);
    page.views = writeDeviationViews(**pictures, inPlan, s.plannedAgainstOutcome.vertexSignedMm, -s.plannedAgainstOutcome.histogram.lowMm,
                                     folder / "views");
  }
  page.comparison = &s.plannedAgainstOutcome;
  return page;
}

// The devices' own surfaces given on the command line, each to the plan's one device of its kind.
void attachOwnSurfaces(PlannedDevices& planned, const PostopArguments& arguments, std::vector<TriMesh>& surfaces) {
  surfaces.reserve(2);
  for (const auto& [kind, path, iso] : {std::tuple{PlannedDevice::Kind::Implant, arguments.implant, arguments.implantIso},
                                        std::tuple{PlannedDevice::Kind::Plate, arguments.plate, arguments.plateIso}}) {
    if (path.empty()) continue;
    std::vector<PlannedDevice*> ofKind;
    for (PlannedDevice& device : planned.devices)
      if (device.kind == kind) ofKind.push_back(&device);
    const std::string name = deviceKindName(kind);
    if (ofKind.empty()) throw Error(arguments.plan + " has no " + name + " product for --" + name + " " + path);
    if (ofKind.size() > 1) throw Error(arguments.plan + " has " + std::to_string(ofKind.size()) + " " + name + " products: --" + name + " cannot tell which");
    surfaces.push_back(readComparedShape(path, iso));
    ofKind.front()->achieved = &surfaces.back();
  }
}

void runPostop(const PostopArguments& arguments) {
  const Plan plan = loadPlan(arguments.plan);
  PlanEvaluation evaluation(arguments.plan);
  if ((!arguments.implant.empty() || !arguments.plate.empty()) && arguments.products.empty())
    throw Error("--implant and --plate need the run's products (--products DIR): the implant or plate as it was made");
  PlannedDevices devices;
  if (!arguments.products.empty()) devices = plannedDevices(plan, evaluation, arguments.products);
  else if (hasDevices(plan)) {
    const bool cutsBone = std::any_of(plan.products.begin(), plan.products.end(), [](const Product& p) { return std::holds_alternative<OsteotomyProduct>(p); });
    const std::string message = arguments.plan + " has an implant or a plate: give the folder `calvaria run` made with --products to measure it";
    if (!cutsBone) throw Error(message);
    std::fprintf(stderr, "calvaria: %s\n", message.c_str());
  }
  std::vector<TriMesh> ownSurfaces;
  attachOwnSurfaces(devices, arguments, ownSurfaces);
  PostopOptions options;
  if (!arguments.landmarks.empty()) options.baseLandmarks = readLandmarks(arguments.landmarks);
  const TriMesh postop = readComparedShape(arguments.postop, arguments.iso);
  const auto start = std::chrono::steady_clock::now();
  PostopOutcome outcome;
  try {
    outcome = matchPostop(plan, evaluation, postop, devices, options);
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
  if (!arguments.products.empty()) report["products"] = arguments.products;
  nlohmann::ordered_json base = motionObject(outcome.planToPostop);
  base["matched"] = outcome.baseIsDeviceSkull ? "the skull the implant or plate was designed on" : "the bone segments the plan does not move";
  base["rms_mm"] = detail::rounded(outcome.baseRmsMm);
  if (outcome.baseLandmarkRmsMm) base["landmarks_rms_mm"] = detail::rounded(*outcome.baseLandmarkRmsMm);
  base["iterations"] = outcome.baseIterations;
  base["points"] = outcome.basePoints;
  report["unmoved_bone"] = base;
  std::optional<PictureWriter> pictures;
  std::vector<ComparisonPage> pages;
  nlohmann::ordered_json segments = nlohmann::json::array(), deviceObjects = nlohmann::json::array();
  const std::string postopName = fs::path(arguments.postop).filename().string();
  for (const PieceOutcome& s : outcome.segments) {
    segments.push_back(pieceObject(s));
    pages.push_back(piecePage(s, outcome, postopName, folder / "segments" / s.id, arguments.noPictures ? nullptr : &pictures));
  }
  for (const PieceOutcome& d : outcome.devices) {
    deviceObjects.push_back(pieceObject(d));
    const std::string surfaceName = fs::path(*d.device == PlannedDevice::Kind::Implant ? arguments.implant : arguments.plate).filename().string();
    pages.push_back(piecePage(d, outcome, d.measuredAgainstOwnSurface ? surfaceName : postopName, folder / "devices" / d.id,
                              arguments.noPictures ? nullptr : &pictures));
  }
  report["segments"] = segments;
  report["devices"] = deviceObjects;
  report["seconds"] = detail::rounded(seconds);
  writeFileAtomically(folder / "report.json", report.dump(2) + "\n");
  writeComparisonPdf(folder / "postop.pdf", pages);

  std::printf("%-16s matched: RMS %.3f mm after %d iterations (%zu points)", outcome.baseIsDeviceSkull ? "designed skull" : "unmoved bone",
              outcome.baseRmsMm, outcome.baseIterations, outcome.basePoints);
  if (outcome.baseLandmarkRmsMm) std::printf("; landmarks %.3f mm RMS", *outcome.baseLandmarkRmsMm);
  std::printf("\n");
  for (const auto* pieces : {&outcome.segments, &outcome.devices})
    for (const PieceOutcome& s : *pieces) {
      std::printf("%-16s %s; planned surface %.2f ± %.2f mm from %s", s.label().c_str(), poseError(s).c_str(),
                  s.plannedAgainstOutcome.statistics.unsignedMm.mean, s.plannedAgainstOutcome.statistics.unsignedMm.sd, measuredAgainst(s).c_str());
      if (s.poseFound) std::printf("; own match RMS %.3f mm", s.fitRmsMm);
      std::printf("\n");
    }
  std::printf("time             %.2f s after loading\nwritten          %s (report.json, postop.pdf, %s)\n", seconds, folder.string().c_str(),
              outcome.devices.empty() ? "segments/" : outcome.segments.empty() ? "devices/" : "segments/, devices/");
}

}  // namespace

void addPostopCommand(CLI::App& app) {
  auto* command = app.add_subcommand("postop", "Match the post-operative skull to the plan, segment by segment");
  command->footer(
      "The post-operative skull (a CT or a mask, meshed at a threshold, or a mesh) is matched to the bone\n"
      "the plan leaves where it is; then each bone segment the plan moves is matched on its own by ICP from\n"
      "where the plan puts it. Reports per segment how far from its planned pose it is (its centre's shift\n"
      "and the rotation), how far the planned segment lies from the outcome (a colour map and a histogram),\n"
      "in report.json, postop.pdf and segments/ID/.\n"
      "An implant or a plate (read from the plan's run, --products) is measured against the post-operative\n"
      "skull; its pose is found where its own surface is given (--implant, --plate: segmented on the scan by\n"
      "its material, e.g. a titanium plate at --plate-iso 2000 on the same CT), in devices/ID/. Examples:\n"
      "  calvaria postop case.plan.json postop_ct/ --out postop_check\n"
      "  calvaria postop cranioplasty.plan.json postop_ct/ --products run/ --plate postop_ct/ --plate-iso 2000 --out check");
  static PostopArguments arguments;
  command->add_option("PLAN", arguments.plan, "the plan (.json) whose osteotomies moved the segments")->required();
  command->add_option("POSTOP", arguments.postop, "the post-operative skull: a DICOM folder, a volume, or a mesh")->required();
  command->add_option("--out", arguments.output, "folder for the report and the pictures")->required();
  command->add_option("--iso", arguments.iso, "threshold for a volume (default 300 HU for a CT, 0.5 for a mask)");
  command->add_option("--landmarks", arguments.landmarks,
                      "PAIRS.csv (plan x,y,z, post-op x,y,z) or PLAN.mrk.json,POSTOP.mrk.json: points on the unmoved bone that place "
                      "the scan before ICP");
  command->add_option("--products", arguments.products, "folder where `calvaria run` put the plan's products (its implant, its plate)");
  command->add_option("--implant", arguments.implant, "the implant's own surface on the post-operative scan: a mesh, a mask or a CT");
  command->add_option("--implant-iso", arguments.implantIso, "threshold for --implant's volume");
  command->add_option("--plate", arguments.plate, "the plate's own surface on the post-operative scan: a mesh, a mask or a CT");
  command->add_option("--plate-iso", arguments.plateIso, "threshold for --plate's volume (titanium: about 2000 HU)");
  command->add_flag("--no-pictures", arguments.noPictures, "skip the colour maps (no GPU or lavapipe needed)");
  command->callback([] { runPostop(arguments); });
}

}  // namespace calvaria::app
