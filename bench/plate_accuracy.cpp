// Cranioplasty plate accuracy on the bundled CT skull (meshed as the demo does): defects cut at four
// sites in two sizes, the implant design's outside spanning each, a plate over it (10 mm overlap,
// 0.5 mm, the smoothing by cross-validation). Columns: the intact skull's outer surface over the
// defect (the removed piece's outer faces) to the plate's inside, one way (mean, 95th percentile,
// max; mm) beside the same for the implant's outside the plate is fitted to; the gap of the inside to
// the bone in the overlap (mean, max); the slope change at the defect (degrees); the smoothing GCV
// chose; the plate's thickness (mean ± sd against the 0.5 mm asked); the plate's time after the
// implant design (s). Then its hydroforming die (defaults, the blank let grow to 300 mm to report the
// diameter needed): the blank it needs (mm), the tightest hollow against the 3 mm ball (mm), and its
// time (s). The paper's marks: membrane to design 0.438 ± 0.339 mm; 45 minutes for the plate, 5 for
// the die.
//
//   build/release/bench/plate_accuracy [SITE]
//   build/release/bench/plate_accuracy --set varied [COUNT] [WORD]   (plate_varied.cpp)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/implant/solid_comparison.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "ct_skull.hpp"
#include "one_way_distance.hpp"
#include "plate_narrowing.hpp"

namespace {

using namespace calvaria;

using bench::OneWay;
using bench::oneWayDistance;

Eigen::Vector3d outerSurfaceToward(const SurfaceIndex& skull, const Eigen::Vector3d& direction) {
  const BoundingBox box = boundingBox(skull.mesh());
  const std::vector<SurfaceHit> hits = skull.allHits(0.5 * (box.min + box.max), direction);
  if (hits.empty()) throw Error("no bone in that direction");
  return hits.back().point;
}

}  // namespace

int runVariedPlates(int argc, char** argv);  // plate_varied.cpp

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--set" && std::string(argv[2]) == "varied") return runVariedPlates(argc - 3, argv + 3);
  const std::string only = argc > 1 ? argv[1] : "";
  std::printf("meshing Skull.nrrd as the demo does (smoothing 1 mm, largest piece, 300k triangles)...\n");
  const TriMesh skull = bench::ctSkull(300000);
  const SurfaceIndex skullIndex(skull);
  struct Site {
    const char* name;
    Eigen::Vector3d direction;
  };
  const std::vector<Site> sites = {{"left parietal", Eigen::Vector3d(0.55, 0.35, 0.75).normalized()},
                                   {"right fronto-orbital", Eigen::Vector3d(-0.45, -0.9, -0.05).normalized()},
                                   {"occipital midline", Eigen::Vector3d(0.0, 1.0, 0.15).normalized()},
                                   {"bifrontal midline", Eigen::Vector3d(0.0, -0.8, 0.6).normalized()}};
  std::printf("\n%-21s %3s | %-17s | %-17s | %-11s %6s %8s %-11s %5s | %-5s %6s %5s\n", "defect", "r", "plate mean/95/max", "implant mean/95/max",
              "gap mean/max", "slope", "smooth", "thickness", "time", "blank", "hollow", "time");
  std::printf("(left out: heights far off the first fit)\n");
  for (const Site& site : sites) {
    if (std::string(site.name).find(only) == std::string::npos) continue;
    for (const double radius : {20.0, 30.0}) {
      DefectSpec spec;
      spec.centre = outerSurfaceToward(skullIndex, site.direction);
      spec.radius = radius;
      spec.cylinderHalfLength = 12.0 + radius * radius / 180.0 + 10.0;
      try {
        const DefectResult defect = makeDefect(skull, spec);
        ImplantDesignOptions options;
        options.defectCentre = spec.centre;
        const ImplantDesign design = designImplant(defect.defective, options);
        // Where the overlap runs off the bone, narrowed toward that side as a surgeon would; the
        // narrowed sides are printed after the row.
        PlateOptions plateOptions;
        std::string narrowed;
        const auto start = std::chrono::steady_clock::now();
        const std::optional<CranioplastyPlate> made = bench::plateNarrowedWhereOffBone(defect.defective, design.solid.outerSurface, plateOptions, narrowed);
        const CranioplastyPlate& plate = *made;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const TriMesh truth = outerFacesAlong(defect.piece, design.patch);
        const OneWay toPlate = oneWayDistance(truth, plate.inside), toImplant = oneWayDistance(truth, design.solid.outerSurface);
        std::printf("%-21s %3.0f | %5.2f %5.2f %5.2f | %5.2f %5.2f %5.2f | %5.3f %5.3f %6.1f %8.3g %5.3f±%5.3f %5.2f | ", site.name, radius,
                    toPlate.mean, toPlate.p95, toPlate.max, toImplant.mean, toImplant.p95, toImplant.max, plate.overlapGapMean,
                    plate.overlapGapMax, plate.borderSlopeChangeDegrees, plate.smoothing, plate.thicknessMean, plate.thicknessSd, seconds);
        try {
          DieOptions dieOptions;
          dieOptions.blankDiameterMm = 300.0;
          const auto dieStart = std::chrono::steady_clock::now();
          const HydroformingDie die = makeDie(plate.solid, dieOptions);
          const double dieSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - dieStart).count();
          std::printf("%5.0f %6.2f %5.2f  left out %d%s%s\n", die.neededBlankDiameterMm, die.smallestHollowRadiusMm, dieSeconds, plate.heightsLeftOut,
                      narrowed.empty() ? "" : ", overlap toward ", narrowed.c_str());
        } catch (const Error& error) {
          std::printf("die failed: %s\n", error.what());
        }
      } catch (const Error& error) {
        std::printf("%-21s %3.0f failed: %s\n", site.name, radius, error.what());
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
