#include <chrono>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"
#include "calvaria/planning/plate/plate_report_object.hpp"
#include "commands.hpp"

namespace calvaria::app {
namespace {

struct DieArguments {
  std::string plate, output, report, trench;
  DieOptions options;
};

// --trench W,D in mm.
void readTrench(const std::string& text, DieOptions& options) {
  std::stringstream in(text);
  char comma = 0;
  double width = 0.0, depth = 0.0;
  if (!(in >> width >> comma >> depth) || comma != ',' || !in.eof() || !std::isfinite(width) || !std::isfinite(depth))
    throw Error("--trench: expected WIDTH,DEPTH in mm, got '" + text + "'");
  options.trenchWidthMm = width;
  options.trenchDepthMm = depth;
}

void writeDieReport(const std::string& file, const HydroformingDie& die, const DieArguments& arguments, double seconds) {
  nlohmann::ordered_json report;
  report["die"] = arguments.output;
  report["plate"] = arguments.plate;
  const nlohmann::ordered_json figures = dieReportObject(die, arguments.options);
  for (const auto& [key, value] : figures.items()) report[key] = value;
  report["seconds"] = seconds;
  writeFileAtomically(file, report.dump(2) + "\n");
}

void runDie(DieArguments& arguments, const CLI::App& command) {
  meshFormatOf(arguments.output);
  if (command.count("--trench")) readTrench(arguments.trench, arguments.options);
  checkDieOptions(arguments.options);
  const TriMesh plate = readMesh(arguments.plate);
  const auto start = std::chrono::steady_clock::now();
  HydroformingDie die;
  try {
    die = makeDie(plate, arguments.options);
  } catch (const Error& error) {
    throw Error(arguments.plate + ": " + error.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeMesh(arguments.output, die.solid);
  if (!arguments.report.empty()) writeDieReport(arguments.report, die, arguments, seconds);

  const DieOptions& o = arguments.options;
  std::printf("die              %s: %lld triangles, %.0f mm across, %.1f mm high\n", arguments.output.c_str(),
              static_cast<long long>(die.solid.F.rows()), die.footprintDiameterMm, die.heightMm);
  std::printf("press axis       (%.3f, %.3f, %.3f), the block's bottom square to it\n", die.axis.x(), die.axis.y(), die.axis.z());
  std::printf("top              plate, %.0f mm extension, trench %.1f x %.1f mm, collar %.1f mm over %.0f mm and %.0f mm flat\n", o.extensionMm,
              o.trenchWidthMm, o.trenchDepthMm, o.collarHeightMm, o.collarRampMm, o.collarTopMm);
  std::printf("plate on top     within %.3f mm; the plate %.3f ± %.3f mm thick along the axis\n", die.plateToTopMaxMm, die.plateThicknessMean,
              die.plateThicknessSd);
  std::printf("blank            needs %.0f mm across (given %.0f mm)\n", std::ceil(die.neededBlankDiameterMm), o.blankDiameterMm);
  std::printf("3-axis milling   %s with a %.1f mm ball end: steepest top face %.1f degrees, tightest hollow %.2f mm radius\n",
              die.millable ? "millable" : "NOT millable", o.toolRadiusMm, die.steepestTopDegrees, die.smallestHollowRadiusMm);
  std::printf("time             %.2f s after loading\n", seconds);
}

}  // namespace

void addDieCommand(CLI::App& app) {
  auto* command = app.add_subcommand("die", "Design the hydroforming die a cranioplasty plate is pressed on");
  command->footer(
      "Takes a plate as `calvaria plate` writes it, continues its inside along the tangent beyond the\n"
      "outline (the extension), cuts a trench round it and raises a collar beyond for clamping the blank,\n"
      "on a block whose bottom is square to the press axis; checks that the blank covers it and that a\n"
      "ball-end tool can mill it along the axis. Example:\n"
      "  calvaria die plate.stl --out die.stl --extension 12 --trench 6,2 --collar 5 --report die.json");
  static DieArguments arguments;
  command->add_option("PLATE", arguments.plate, "the plate (.stl, .obj, .ply), as calvaria plate writes it")->required();
  command->add_option("--out", arguments.output, "the die (.stl, .obj, .ply)")->required();
  command->add_option("--report", arguments.report, "also write the die's figures as JSON");
  command->add_option("--extension", arguments.options.extensionMm, "mm the plate is continued beyond its outline (default 15)");
  command->add_option("--trench", arguments.trench, "trench WIDTH,DEPTH in mm (default 6,2; 0 depth: none)");
  command->add_option("--collar", arguments.options.collarHeightMm, "collar height in mm (default 5)");
  command->add_option("--tool-radius", arguments.options.toolRadiusMm, "ball-end tool radius in mm for the milling check (default 3)");
  command->add_option("--blank", arguments.options.blankDiameterMm, "circular blank diameter in mm (default 150)");
  command->callback([command] { runDie(arguments, *command); });
}

}  // namespace calvaria::app
