// bench/plate_accuracy --set varied: plates (and their dies) over the varied defects of
// tests/support/varied_defects.hpp, one row per case, then a table per axis and overall.
//
//   plate_accuracy --set varied [COUNT] [WORD] [--keep FOLDER]
//
// Each defect is spanned by the implant design given the centre it was cut at (finding defects is
// the implant bench's figure), and a plate is made over it with the defaults (10 mm overlap, 0.5 mm,
// the smoothing by cross-validation); where the overlap runs off the bone it is narrowed to 5 mm
// toward that side, as a surgeon would (again: halved, to 2.5 mm), up to three sides (noted). Columns: the removed bone's outer
// surface to the plate's inside (mean, 95th percentile; mm, one way: the plate also covers the overlap), the gap of the inside to the
// bone in the overlap (mean, max), the slope change at the defect (degrees), the plate's time after
// the design (s), and its die (the blank let grow to 300 mm): the blank needed (mm), the tightest
// hollow (mm), millable with the 3 mm ball. A refused plate counts as a miss. --keep writes each
// case's skull (STL) and the centre it was cut at (caseNN_centre.txt, for --defect-center) into FOLDER.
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
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"
#include "one_way_distance.hpp"
#include "plate_narrowing.hpp"
#include "varied_arguments.hpp"
#include "varied_defects.hpp"

namespace {

using namespace calvaria;
using calvaria::testing::VariedDefectCase;

struct PlateOutcome {
  VariedDefectCase item;
  bool made = false, narrowed = false, millable = false;
  double mean = 0.0, hd95 = 0.0, gapMean = 0.0, gapMax = 0.0, slope = 0.0, seconds = 0.0, blank = 0.0, hollow = 0.0;
};

using bench::median;

double highest(const std::vector<double>& values) { return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end()); }

void printTable(const std::string& axis, const std::vector<PlateOutcome>& outcomes, const std::function<std::string(const PlateOutcome&)>& keyOf) {
  std::map<std::string, std::vector<const PlateOutcome*>> groups;
  for (const PlateOutcome& o : outcomes) groups[keyOf(o)].push_back(&o);
  std::printf("\n%-18s %3s %6s %6s %7s %7s %7s %7s %7s %7s %7s\n", axis.c_str(), "n", "made", "narrow", "mean~", "mean^", "p95~", "gap~",
              "gapmax~", "millable", "time~");
  for (const auto& [key, group] : groups) {
    std::vector<double> mean, hd95, gap, gapMax, seconds;
    int made = 0, narrowed = 0, millable = 0;
    for (const PlateOutcome* o : group) {
      if (!o->made) continue;
      ++made;
      narrowed += o->narrowed;
      millable += o->millable;
      mean.push_back(o->mean);
      hd95.push_back(o->hd95);
      gap.push_back(o->gapMean);
      gapMax.push_back(o->gapMax);
      seconds.push_back(o->seconds);
    }
    const double n = static_cast<double>(group.size());
    std::printf("%-18s %3zu %5.0f%% %6d %7.2f %7.2f %7.2f %7.3f %7.2f %6.0f%% %7.2f\n", key.c_str(), group.size(), 100.0 * made / n, narrowed,
                median(mean), highest(mean), median(hd95), median(gap), median(gapMax), 100.0 * millable / n, median(seconds));
  }
}

}  // namespace

int runVariedPlates(int argc, char** argv) {
  const auto [count, only, keep] = bench::variedArguments(argc, argv);
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / "calvaria-varied-defects";
  testing::VariedDefectMaker maker(CALVARIA_ASSETS, CALVARIA_VTK_MESHER, scratch);
  std::vector<PlateOutcome> outcomes;
  std::printf("%-58s %6s %6s %6s %6s %6s %6s | %5s %6s  %s\n", "case", "mean", "p95", "gap", "gapmax", "slope", "time", "blank", "hollow", "notes");
  for (const VariedDefectCase& item : testing::variedDefectCases(count)) {
    if (item.label().find(only) == std::string::npos) continue;
    PlateOutcome o;
    o.item = item;
    testing::MadeDefect made;
    try {
      made = maker.make(item);
    } catch (const Error& error) {
      std::printf("%-58s cannot cut: %s\n", item.label().c_str(), error.what());
      continue;
    }
    if (keep) {
      writeMesh(*keep / fmt::format("case{:02}_skull.stl", item.index), made.defective);
      writeFileAtomically(*keep / fmt::format("case{:02}_centre.txt", item.index),
                          fmt::format("{:.3f},{:.3f},{:.3f}\n", made.centre.x(), made.centre.y(), made.centre.z()));
    }
    std::string notes;
    try {
      ImplantDesignOptions given;
      given.defectCentre = made.centre;
      const ImplantDesign design = designImplant(made.defective, given);
      PlateOptions options;
      std::string narrowed;
      const auto start = std::chrono::steady_clock::now();
      const std::optional<CranioplastyPlate> plate = bench::plateNarrowedWhereOffBone(made.defective, design.solid.outerSurface, options, narrowed);
      if (!narrowed.empty()) notes += "overlap toward " + narrowed + "; ", o.narrowed = true;
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      o.made = true;
      const bench::OneWay toPlate = bench::oneWayDistance(outerFacesAlong(made.piece, design.patch), plate->inside);
      o.mean = toPlate.mean;
      o.hd95 = toPlate.p95;
      o.gapMean = plate->overlapGapMean, o.gapMax = plate->overlapGapMax, o.slope = plate->borderSlopeChangeDegrees;
      try {
        DieOptions dieOptions;
        dieOptions.blankDiameterMm = 300.0;
        const HydroformingDie die = makeDie(plate->solid, dieOptions);
        o.blank = die.neededBlankDiameterMm, o.hollow = die.smallestHollowRadiusMm, o.millable = die.millable;
      } catch (const Error& error) {
        notes += std::string("die refused: ") + error.what();
      }
    } catch (const Error& error) {
      notes += std::string("refused: ") + std::string(error.what()).substr(0, 160);
    }
    if (o.made)
      std::printf("%-58s %6.2f %6.2f %6.3f %6.2f %6.1f %6.2f | %5.0f %6.2f  %s\n", item.label().c_str(), o.mean, o.hd95, o.gapMean, o.gapMax, o.slope,
                  o.seconds, o.blank, o.hollow, notes.c_str());
    else
      std::printf("%-58s %s\n", item.label().c_str(), notes.c_str());
    std::fflush(stdout);
    outcomes.push_back(o);
  }
  std::printf("\nmedians (~) and the largest (^) over the plates made; mean and p95: the removed bone's outer surface to the plate's"
              " inside (mm); millable: of all cases, the die millable with the 3 mm ball\n");
  printTable("wall", outcomes, [](const PlateOutcome& o) { return std::string(testing::wallName(o.item.wall)); });
  printTable("outline", outcomes, [](const PlateOutcome& o) { return std::string(testing::outlineName(o.item.outline)); });
  printTable("mesher", outcomes, [](const PlateOutcome& o) { return std::string(testing::mesherName(o.item.mesher)); });
  printTable("site", outcomes, [](const PlateOutcome& o) { return o.item.site; });
  printTable("size (r, mm)", outcomes, [](const PlateOutcome& o) {
    return std::string(o.item.spec.radius < 25.0 ? "12-25" : o.item.spec.radius < 38.0 ? "25-38" : "38-50");
  });
  printTable("overall", outcomes, [](const PlateOutcome&) { return std::string("all"); });
  return 0;
}
