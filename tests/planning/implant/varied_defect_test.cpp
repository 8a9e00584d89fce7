// Implants for defects made as patients have them (tests/support/varied_defects.hpp): one case of
// each wall kind, each meshed another way (Calvaria's mesh cut, the bone removed in the mask and
// meshed by Calvaria, VTK's marching cubes raw, smoothed, and decimated to 100k), each skull in a
// random pose. Each implant is designed as a user would, without its centre where the defect is
// found, and compared with the bone removed. Tolerances in mm; bench/implant_accuracy --set varied
// runs all 48 cases.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/implant/solid_comparison.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"
#include "test_folder.hpp"
#include "varied_defects.hpp"

namespace calvaria {
namespace {

struct Expected {
  double mean;    // mm, whole implant surface against the removed bone's, both ways
  double dice;    // at 0.5 mm
  double volumeLow, volumeHigh;  // implant volume over the removed bone's
};

void checkCase(int index, const Expected& expected) {
  const auto cases = testing::variedDefectCases();
  const testing::VariedDefectCase& item = cases.at(static_cast<std::size_t>(index));
  SCOPED_TRACE(item.label());
  testing::VariedDefectMaker maker(CALVARIA_ASSETS, CALVARIA_VTK_MESHER, testing::freshTestFolder("varied-defect"),
                                   readMesh(std::filesystem::path(CALVARIA_TEST_DATA) / "ct_skull_40k.stl"));
  const testing::MadeDefect made = maker.make(item);
  ImplantDesignOptions options;
  options.defectCentre = made.centre;
  const ImplantDesign design = designImplant(made.defective, options);
  // Closed, outward and free of self-intersections, whatever the wall.
  EXPECT_TRUE(isWatertight(design.solid.mesh));
  EXPECT_GT(signedVolume(design.solid.mesh), 0.0);
  EXPECT_EQ(selfIntersectingFacePairs(design.solid.mesh), 0u);
  const SurfaceDeviation deviation = surfaceDeviation(design.solid.mesh, made.piece);
  EXPECT_LT(deviation.mean, expected.mean);
  EXPECT_GT(diceOfSolids(design.solid.mesh, made.piece, 0.5), expected.dice);
  const double volume = design.solid.volume / made.removedVolume;
  EXPECT_GT(volume, expected.volumeLow);
  EXPECT_LT(volume, expected.volumeHigh);
  // The report's confidence: the side follows the defect's wall (a gap of at most a voxel on average),
  // the border met bone all round, and the template's prediction of the bone is within a quarter.
  EXPECT_TRUE(design.insideFollowsWall) << design.insidePlacement;
  EXPECT_LT(design.sideWallGapMean, 0.8);
  EXPECT_EQ(design.openBorderFraction, 0.0);
  EXPECT_NEAR(design.solid.volume / design.predictedBoneVolume, 1.0, 0.25);
  // The located radius reaches the rim, where the outer table begins beyond the wall (the templates'
  // ring begins there): on a wall no wider inside than out, the removed bone's widest reach from the
  // axis, within 2 mm (measured: 0.0-0.8 mm short; where it was taken where bone begins, a 34°
  // outward bevel's wall lay on the ring and the template followed it, Dice 0.62).
  double pieceReach = 0.0;
  for (Eigen::Index v = 0; v < made.piece.V.rows(); ++v)
    pieceReach = std::max(pieceReach, design.patch.flatten(made.piece.V.row(v).transpose()).norm());
  if (item.spec.bevelDegrees >= 0.0) {
    EXPECT_NEAR(design.defectRadius, pieceReach, 2.0);
  }
  std::printf("case %d: mean %.2f mm, Dice %.3f, volume %.2f, side-wall gap %.2f mm, volume over predicted %.2f, radius %.1f of %.1f mm\n",
              index, deviation.mean, diceOfSolids(design.solid.mesh, made.piece, 0.5), volume, design.sideWallGapMean,
              design.solid.volume / design.predictedBoneVolume, design.defectRadius, pieceReach);
}

// The targets (one-sided: mean <= 1.0 mm, Dice >= 0.85; midline: mean <= 1.5 mm, Dice >= 0.75;
// volume within 10 %) where they are met; where not yet, the figures measured now less a margin, so
// that they only get better (the README's implant section lists the gaps).
// Measured: mean 0.40 mm, Dice 0.930, volume 1.03.
TEST(VariedDefect, PerpendicularWallCutAsAMesh) { checkCase(0, {1.0, 0.85, 0.9, 1.1}); }
// Midline, 34° bevel, the edge rounded by the mask's smoothing: measured mean 0.62 mm, Dice 0.888,
// volume 0.98 (it was mean 2.00 mm, Dice 0.616 with the templates' ring on the bevelled wall).
TEST(VariedDefect, BevelledOutwardRemovedInTheMaskMeshedByCalvaria) { checkCase(1, {1.0, 0.85, 0.9, 1.1}); }
// The inside reaches under the overhang to the inner table's rim: measured mean 0.48 mm, Dice 0.896,
// volume 0.93 (it was Dice 0.83, volume 0.79 with the inside's border under the outside's).
TEST(VariedDefect, BevelledInwardMeshedByVtkMarchingCubes) { checkCase(2, {1.0, 0.85, 0.9, 1.1}); }
// Measured: mean 0.57 mm, Dice 0.897, volume 1.01.
TEST(VariedDefect, RaggedWallMeshedByVtkAndDecimated) { checkCase(4, {1.0, 0.85, 0.9, 1.1}); }
// Measured: mean 0.49 mm, Dice 0.901, volume 1.01 (it was Dice 0.82, volume 0.74).
TEST(VariedDefect, BallCarvedMeshedByVtkSmoothed) { checkCase(28, {1.0, 0.85, 0.9, 1.1}); }

}  // namespace
}  // namespace calvaria
