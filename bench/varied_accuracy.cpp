// bench/implant_accuracy --set varied: implants for the varied defects of
// tests/support/varied_defects.hpp, one row per case, then a table per axis and overall.
//
//   implant_accuracy --set varied [COUNT] [WORD] [--keep FOLDER]
//
// Each case is first designed as a new user would, without a centre ("found": the design's defect
// centre within the defect's radius of where it was cut). When the defect is not found, or found
// elsewhere, it is designed again given the centre it was cut at; its figures are those of that
// design. Columns: solid deviation (mean, HD95 in mm, both ways between the implant's whole surface
// and the removed bone's), outer-surface deviation (mean, mm), Dice at 0.5 mm, implant volume over
// the removed bone's, design time after loading (s). A refused design counts as a miss on every
// figure. --keep writes each case's skull, piece and implant (STL) into FOLDER.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/implant/solid_comparison.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "varied_arguments.hpp"
#include "varied_defects.hpp"

namespace {

using namespace calvaria;
using calvaria::testing::VariedDefectCase;

struct Outcome {
  VariedDefectCase item;
  bool found = false, made = false;
  std::string refusal;
  double solidMean = 0.0, solidHd95 = 0.0, outerMean = 0.0, dice = 0.0, volumeRatio = 0.0, seconds = 0.0;
  bool meetsTargets() const {  // issue targets: one-sided 1.0 / 2.0 / 0.85, midline 1.5 / - / 0.75
    if (!made) return false;
    return item.midline ? solidMean <= 1.5 && dice >= 0.75 : solidMean <= 1.0 && solidHd95 <= 2.0 && dice >= 0.85;
  }
  bool volumeWithin10() const { return made && std::abs(volumeRatio - 1.0) <= 0.10; }
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

using bench::median;

void printTable(const std::string& axis, const std::vector<Outcome>& outcomes, const std::function<std::string(const Outcome&)>& keyOf) {
  std::map<std::string, std::vector<const Outcome*>> groups;
  for (const Outcome& o : outcomes) groups[keyOf(o)].push_back(&o);
  std::printf("\n%-18s %3s %6s %6s %7s %7s %7s %6s %6s %7s %7s\n", axis.c_str(), "n", "found", "made", "mean~", "hd95~", "dice~",
              "vol~", "vol10", "targets", "time~");
  for (const auto& [key, group] : groups) {
    std::vector<double> mean, hd95, dice, volume, seconds;
    int found = 0, made = 0, targets = 0, volume10 = 0;
    for (const Outcome* o : group) {
      found += o->found;
      targets += o->meetsTargets();
      volume10 += o->volumeWithin10();
      if (!o->made) continue;
      ++made;
      mean.push_back(o->solidMean);
      hd95.push_back(o->solidHd95);
      dice.push_back(o->dice);
      volume.push_back(o->volumeRatio);
      seconds.push_back(o->seconds);
    }
    const double n = static_cast<double>(group.size());
    std::printf("%-18s %3zu %5.0f%% %5.0f%% %7.2f %7.2f %7.3f %6.2f %5.0f%% %6.0f%% %7.2f\n", key.c_str(), group.size(), 100.0 * found / n,
                100.0 * made / n, median(mean), median(hd95), median(dice), median(volume), 100.0 * volume10 / n, 100.0 * targets / n,
                median(seconds));
  }
}

}  // namespace

int runVariedSet(int argc, char** argv) {
  const auto [count, only, keep] = bench::variedArguments(argc, argv);
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / "calvaria-varied-defects";
  testing::VariedDefectMaker maker(CALVARIA_ASSETS, CALVARIA_VTK_MESHER, scratch);
  std::vector<Outcome> outcomes;
  std::printf("%-58s %5s %6s %6s %6s %6s %6s %6s  %s\n", "case", "found", "mean", "hd95", "outer", "dice", "vol", "time", "notes");
  for (const VariedDefectCase& item : testing::variedDefectCases(count)) {
    if (item.label().find(only) == std::string::npos) continue;
    Outcome o;
    o.item = item;
    testing::MadeDefect made;
    try {
      made = maker.make(item);
    } catch (const Error& error) {
      std::printf("%-58s cannot cut: %s\n", item.label().c_str(), error.what());
      continue;
    }
    const SurfaceIndex skull(made.defective);
    std::string notes;
    std::optional<ImplantDesign> design;
    double seconds = 0.0;
    auto attempt = [&](const ImplantDesignOptions& options) {
      const auto start = std::chrono::steady_clock::now();
      try {
        design = designImplant(skull, options);
        seconds = secondsSince(start);
        return true;
      } catch (const Error& error) {
        design.reset();
        o.refusal = error.what();
        return false;
      }
    };
    if (attempt({})) {
      o.found = (design->patch.centre - made.centre).norm() < item.spec.radius;
      if (!o.found) notes += fmt::format("found elsewhere, {:.0f} mm off; ", (design->patch.centre - made.centre).norm());
    } else {
      notes += "not found: " + o.refusal.substr(0, 120) + "; ";
    }
    if (!o.found) {
      ImplantDesignOptions given;
      given.defectCentre = made.centre;
      attempt(given);
    }
    if (design) {
      o.made = true;
      o.seconds = seconds;
      const SurfaceDeviation solid = surfaceDeviation(design->solid.mesh, made.piece);
      o.solidMean = solid.mean;
      o.solidHd95 = solid.hd95;
      o.outerMean = surfaceDeviation(design->solid.outerSurface, outerFacesAlong(made.piece, design->patch)).mean;
      o.dice = diceOfSolids(design->solid.mesh, made.piece, 0.5);
      o.volumeRatio = design->solid.volume / made.removedVolume;
      notes += fmt::format("{}", referenceMethodName(design->referenceMethod));
      if (keep) writeMesh(*keep / fmt::format("case{:02}_implant.stl", item.index), design->solid.mesh);
    } else {
      notes += "refused: " + o.refusal.substr(0, 160);
    }
    if (keep) {
      writeMesh(*keep / fmt::format("case{:02}_skull.stl", item.index), made.defective);
      writeMesh(*keep / fmt::format("case{:02}_piece.stl", item.index), made.piece);
    }
    if (o.made)
      std::printf("%-58s %5s %6.2f %6.2f %6.2f %6.3f %6.2f %6.2f  %s\n", item.label().c_str(), o.found ? "yes" : "no", o.solidMean, o.solidHd95,
                  o.outerMean, o.dice, o.volumeRatio, o.seconds, notes.c_str());
    else
      std::printf("%-58s %5s %s\n", item.label().c_str(), o.found ? "yes" : "no", notes.c_str());
    std::fflush(stdout);
    outcomes.push_back(o);
  }
  std::printf("\nmedians (~) over the designs made; vol10: implant volume within 10%% of the removed bone; targets: one-sided mean <= 1.0,"
              " HD95 <= 2.0, Dice >= 0.85; midline mean <= 1.5, Dice >= 0.75\n");
  printTable("wall", outcomes, [](const Outcome& o) { return std::string(testing::wallName(o.item.wall)); });
  printTable("outline", outcomes, [](const Outcome& o) { return std::string(testing::outlineName(o.item.outline)); });
  printTable("mesher", outcomes, [](const Outcome& o) { return std::string(testing::mesherName(o.item.mesher)); });
  printTable("site", outcomes, [](const Outcome& o) { return o.item.site; });
  printTable("side", outcomes, [](const Outcome& o) { return std::string(o.item.midline ? "midline" : "one-sided"); });
  printTable("size (r, mm)", outcomes, [](const Outcome& o) {
    return std::string(o.item.spec.radius < 25.0 ? "12-25" : o.item.spec.radius < 38.0 ? "25-38" : "38-50");
  });
  printTable("overall", outcomes, [](const Outcome&) { return std::string("all"); });
  return 0;
}
