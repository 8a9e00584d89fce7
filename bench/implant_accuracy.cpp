// Implant accuracy on the bundled CT skull: cuts defects at four sites in two sizes, designs implants
// with each template method, with and without smoothing, and compares each with the removed bone.
//
//   build/release/bench/implant_accuracy [SITE]     (SITE: only the sites whose name contains it)
//   build/release/bench/implant_accuracy --set varied [COUNT] [WORD]
//       the varied defects of tests/support/varied_defects.hpp (48 unless COUNT; WORD: only the
//       cases whose label holds it), a table per axis and overall (varied_accuracy.cpp)
//
// Columns: outer-surface deviation (mean, RMS, 95th-percentile Hausdorff, max; mm, both ways between
// the implant's outside and the removed piece's outer surface), Dice of the solids voxelised at
// 0.5 mm, and design time after loading (s). "found" rows let the implant find the defect itself;
// the others are given the centre the defect was cut at. "sphere" is the sphere bent onto the ring
// of bone around the defect (bent_sphere_reference.hpp), "plain sphere" the fitted sphere alone
// (`calvaria implant --plain-sphere`).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/implant/solid_comparison.hpp"
#include "calvaria/planning/implant/symmetry_plane.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace {

using namespace calvaria;

struct Site {
  const char* name;
  Eigen::Vector3d direction;  // from the skull's centre, LPS (x left, y back, z up)
};

// The outermost bone along a direction from the centre of the skull's bounding box.
Eigen::Vector3d outerSurfaceToward(const SurfaceIndex& skull, const Eigen::Vector3d& direction) {
  const BoundingBox box = boundingBox(skull.mesh());
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  const std::vector<SurfaceHit> hits = skull.allHits(centre, direction);
  if (hits.empty()) throw Error("no bone in that direction");
  return hits.back().point;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runVariedSet(int argc, char** argv);  // varied_accuracy.cpp

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--set" && std::string(argv[2]) == "varied") return runVariedSet(argc - 3, argv + 3);
  const std::string only = argc > 1 ? argv[1] : "";
  MeshFromVolumeOptions meshing;
  meshing.iso = 0.5;
  meshing.smoothingSigmaMm = 1.0;
  meshing.largestComponentOnly = true;
  meshing.targetTriangles = 300000;
  std::printf("meshing Skull.nrrd as the demo does (smoothing 1 mm, largest piece, 300k triangles)...\n");
  const TriMesh skull = meshFromVolume(readVolume(std::filesystem::path(CALVARIA_ASSETS) / "volumes" / "Skull.nrrd"), meshing).mesh;
  const SurfaceIndex skullIndex(skull);

  const std::vector<Site> sites = {{"left parietal", Eigen::Vector3d(0.55, 0.35, 0.75).normalized()},
                                   {"right fronto-orbital", Eigen::Vector3d(-0.45, -0.9, -0.05).normalized()},
                                   {"occipital midline", Eigen::Vector3d(0.0, 1.0, 0.15).normalized()},
                                   {"bifrontal midline", Eigen::Vector3d(0.0, -0.8, 0.6).normalized()}};
  std::printf("\n%-21s %3s %-13s %-6s %6s %6s %6s %6s %6s %6s  %s\n", "defect", "r", "template", "smooth", "mean", "rms", "hd95",
              "max", "dice", "time", "notes");
  for (const Site& site : sites) {
    if (std::string(site.name).find(only) == std::string::npos) continue;
    for (double radius : {20.0, 45.0}) {
      DefectSpec spec;
      spec.centre = outerSurfaceToward(skullIndex, site.direction);
      spec.radius = radius;
      // Through the whole bone at the rim (on a head of about 90 mm radius the outer table drops by
      // r²/180 there, and the bone is up to 10 mm thick), short of the structures deeper in.
      spec.cylinderHalfLength = 12.0 + radius * radius / 180.0 + 10.0;
      DefectResult defect;
      try {
        defect = makeDefect(skull, spec);
      } catch (const Error& error) {
        std::printf("%-21s %3.0f cannot cut: %s\n", site.name, radius, error.what());
        continue;
      }
      std::printf("%-21s %3.0f cut at (%.0f, %.0f, %.0f)\n", site.name, radius, spec.centre.x(), spec.centre.y(), spec.centre.z());
      const SurfaceIndex pieceIndex(defect.piece);  // for the removed bone's thickness in each row
      struct Variant {
        const char* label;
        ReferenceMethod method;
        bool smooth, hint, bend = true;
      };
      for (const Variant& variant : {Variant{"auto(found)", ReferenceMethod::Automatic, true, false},
                                     Variant{"auto", ReferenceMethod::Automatic, true, true},
                                     Variant{"mirror", ReferenceMethod::Mirror, false, true}, Variant{"mirror", ReferenceMethod::Mirror, true, true},
                                     Variant{"sphere", ReferenceMethod::Sphere, false, true}, Variant{"sphere", ReferenceMethod::Sphere, true, true},
                                     Variant{"plain sphere", ReferenceMethod::Sphere, true, true, false}}) {
        ImplantDesignOptions options;
        options.referenceMethod = variant.method;
        options.bendSphereToRing = variant.bend;
        if (variant.hint) options.defectCentre = spec.centre;
        if (!variant.smooth) options.smoothing.iterations = 0;
        try {
          const auto start = std::chrono::steady_clock::now();
          const ImplantDesign design = designImplant(defect.defective, options);
          const double seconds = secondsSince(start);
          const TriMesh truthOuter = outerFacesAlong(defect.piece, design.patch);
          const SurfaceDeviation deviation = surfaceDeviation(design.solid.outerSurface, truthOuter);
          const double dice = diceOfSolids(design.solid.mesh, defect.piece, 0.5);
          std::string notes = std::string("used ") + referenceMethodName(design.referenceMethod) +
                              fmt::format(", volume {:.2f} of the piece's", design.solid.volume / defect.removedVolume);
          // The removed bone's thickness along the axis at the defect's middle, beside the bone's
          // thickness at the border that the implant's inside follows.
          const std::vector<SurfaceHit> through =
              pieceIndex.allHits(design.patch.centre + 40.0 * design.patch.axis, -design.patch.axis, 80.0);
          if (through.size() >= 2)
            notes += fmt::format(", bone {:.1f} mm thick in the middle, {:.1f} at the border", through[1].distance - through[0].distance,
                                 design.medianBoneThickness);
          if (design.referenceBendAtCentre) notes += fmt::format(", bent {:+.1f} mm at the centre", *design.referenceBendAtCentre);
          if (design.found)
            notes += fmt::format(", found {} {:.0f} mm off, at ({:.0f}, {:.0f}, {:.0f})", design.found->evidence,
                                 (design.patch.centre - spec.centre).norm(), design.patch.centre.x(), design.patch.centre.y(),
                                 design.patch.centre.z());
          std::printf("%-21s %3.0f %-13s %-6s %6.2f %6.2f %6.2f %6.2f %6.3f %6.2f  %s\n", site.name, radius, variant.label,
                      variant.smooth ? "yes" : "no", deviation.mean, deviation.rms, deviation.hd95, deviation.max, dice, seconds,
                      notes.c_str());
        } catch (const Error& error) {
          std::printf("%-21s %3.0f %-13s %-6s failed: %s\n", site.name, radius, variant.label, variant.smooth ? "yes" : "no", error.what());
        }
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
