// The hydroforming die under a cranioplasty plate made over a vault (a sphere of radius 90 mm with a
// round or oval defect, in two poses): its top carries the plate's inside exactly, continues it along
// its tangent for the extension, then the trench (its depth and width as asked, its floor an arc of
// 3.25 mm or more that the 3 mm ball reaches), then the collar rising by its height; the block is closed, square to
// the press axis underneath, millable along it, and refused when the blank is too small. mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/grown_polygon.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

constexpr double kRadius = 90.0;

// The die's top under the point p (the first hit coming down the axis from above).
double topHeightUnder(const SurfaceIndex& die, const Eigen::Vector3d& axis, const Eigen::Vector3d& p) {
  const std::optional<SurfaceHit> hit = die.firstHit(p + 200.0 * axis, -axis);
  return hit ? axis.dot(hit->point - p) : std::nan("");
}

TEST(HydroformingDie, CarriesThePlateThenExtensionTrenchAndCollar) {
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.rotate(Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, -1.0, 0.6).normalized()));
  turned.translation() = Eigen::Vector3d(-150.0, 60.0, 420.0);
  struct Case {
    const char* name;
    double a, b;
    Eigen::Vector3d towards;
    Eigen::Isometry3d pose;
  };
  const std::vector<Case> cases = {{"round 20 mm, on top", 20.0, 20.0, Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity()},
                                   {"oval 22 x 12 mm, turned and moved", 22.0, 12.0, Eigen::Vector3d(0.4, 0.9, 0.5), turned}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const testing::CutSphere cut = testing::sphereWithDefect(kRadius, c.a, c.b, c.towards, c.pose);
    const CranioplastyPlate plate = makePlate(cut.skull, cut.cap);
    const DieOptions options;
    const HydroformingDie die = makeDie(plate.solid, options);
    EXPECT_TRUE(isWatertight(die.solid));
    EXPECT_GT(signedVolume(die.solid), 0.0);
    EXPECT_EQ(selfIntersectingFacePairs(die.solid), 0u);
    EXPECT_NEAR(die.axis.dot(plate.axis), 1.0, 0.01);
    EXPECT_LT(die.plateToTopMaxMm, 0.02);
    // The plate's thickness along the axis: 0.5 mm where the plate is square to it, more where it
    // slopes (1/cos of the slope: up to 1.2 times at the border here).
    EXPECT_GT(die.plateThicknessMean, 0.5);
    EXPECT_LT(die.plateThicknessMean, 0.55);
    EXPECT_TRUE(die.millable);
    EXPECT_LT(die.steepestTopDegrees, 80.0);
    // The hollows: the trench's floor (3.25 mm on the level, wider where the extension slopes) and
    // the collar's foot (4.05 mm) are the tightest.
    EXPECT_GT(die.smallestHollowRadiusMm, 3.2);
    EXPECT_LT(die.smallestHollowRadiusMm, 4.1);

    // Along rays out from the plate's middle across the outline: the top against the plate's
    // tangent plane at the outline (the sphere's, by the plate's accuracy).
    const SurfaceIndex top(die.solid);
    const Eigen::Vector3d centre = c.pose.translation();
    double worstExtension = 0.0, worstTrench = 0.0, worstCollar = 0.0;
    const std::size_t count = plate.outline.size();
    for (const std::size_t at : {std::size_t(0), count / 3, 2 * count / 3}) {
      // The tangent plane at the outline point; the outline's outward normal across the axis.
      const Eigen::Vector3d edge = plate.outline[at];
      const Eigen::Vector3d normal = (edge - centre).normalized();
      const Eigen::Vector3d along3 = plate.outline[(at + 1) % count] - plate.outline[(at + count - 1) % count];
      Eigen::Vector3d outward = along3.cross(die.axis).normalized();
      const Eigen::Vector3d away = edge - plate.outline[(at + count / 2) % count];
      if (outward.dot(away) < 0.0) outward = -outward;
      const auto onTangentPlane = [&](double along) {
        // The point `along` (mm, across the axis) out from `edge`, on the plane tangent there.
        const Eigen::Vector3d flat = edge + along * outward;
        return flat - (normal.dot(flat - edge) / normal.dot(die.axis)) * die.axis;
      };
      // The outline's distance across the axis grows the same as along it: the zones by `along`.
      for (double along = 1.0; along < options.extensionMm - 1.0; along += 2.0)
        worstExtension = std::max(worstExtension, std::abs(topHeightUnder(top, die.axis, onTangentPlane(along))));
      const double trenchMiddle = options.extensionMm + 0.5 * options.trenchWidthMm;
      worstTrench = std::max(worstTrench, std::abs(topHeightUnder(top, die.axis, onTangentPlane(trenchMiddle)) + options.trenchDepthMm));
      const double collarTop = options.extensionMm + options.trenchWidthMm + options.collarRampMm + 0.5 * options.collarTopMm;
      worstCollar = std::max(worstCollar, std::abs(topHeightUnder(top, die.axis, onTangentPlane(collarTop)) - options.collarHeightMm));
    }
    // The extension within 0.1 mm of the tangent plane over its 15 mm (a quarter of a degree: the
    // outline is smoothed, the planes of neighbouring outline points blended); the trench's floor
    // within 0.2 mm of its depth; the collar's top, where the blend is widest, within 0.4 mm of its
    // height (it clamps the blank's border; its exact height does not shape the plate).
    EXPECT_LT(worstExtension, 0.1);
    EXPECT_LT(worstTrench, 0.2);
    EXPECT_LT(worstCollar, 0.4);
    // The block's bottom square to the axis, the base under the top's lowest point.
    double lowest = 1e9, highest = -1e9;
    for (Eigen::Index v = 0; v < die.solid.V.rows(); ++v) {
      lowest = std::min(lowest, die.axis.dot(die.solid.V.row(v).transpose() - centre));
      highest = std::max(highest, die.axis.dot(die.solid.V.row(v).transpose() - centre));
    }
    EXPECT_NEAR(highest - lowest, die.heightMm, 1e-6);
    EXPECT_GT(die.neededBlankDiameterMm, die.footprintDiameterMm);
    EXPECT_LT(die.neededBlankDiameterMm, kDieBlankDiameterMm);
    std::printf("%s: plate to top %.4f mm; extension %.3f, trench floor %.3f, collar top %.3f mm off; hollow %.2f mm; steepest %.1f deg; "
                "blank %.0f mm, footprint %.0f mm, height %.1f mm\n",
                c.name, die.plateToTopMaxMm, worstExtension, worstTrench, worstCollar, die.smallestHollowRadiusMm, die.steepestTopDegrees,
                die.neededBlankDiameterMm, die.footprintDiameterMm, die.heightMm);
  }
}

TEST(HydroformingDie, BadInputIsRefusedByName) {
  const testing::CutSphere cut = testing::sphereWithDefect(kRadius, 20.0, 20.0, Eigen::Vector3d::UnitZ());
  const CranioplastyPlate plate = makePlate(cut.skull, cut.cap);
  const auto refused = [&](const TriMesh& solid, const DieOptions& options, const std::string& phrase) {
    try {
      makeDie(solid, options);
      ADD_FAILURE() << "not refused: " << phrase;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
    }
  };
  DieOptions options;
  // A 4 mm ball does not reach the trench's 3.25 mm floor: made, but not millable.
  options.toolRadiusMm = 4.0;
  const HydroformingDie coarse = makeDie(plate.solid, options);
  EXPECT_FALSE(coarse.millable);
  EXPECT_LT(coarse.smallestHollowRadiusMm, 4.0);
  options = {};
  options.blankDiameterMm = 100.0;
  refused(plate.solid, options, "the blank must be at least");
  options = {};
  options.trenchDepthMm = 4.0;
  refused(plate.solid, options, "deeper than half its width");
  options = {};
  options.extensionMm = -1.0;
  refused(plate.solid, options, "outside 0-60 mm");
  refused(plate.inside, {}, "not a closed solid");
  refused(testing::uvSphere(30.0), {}, "not a thin sheet");
  // An implant-like shell 4 mm thick: no plate.
  PlateOptions thick;
  thick.thicknessMm = 3.0;
  const TriMesh slab = makePlate(cut.skull, cut.cap, thick).solid;
  TriMesh thicker = slab;
  for (Eigen::Index v = 0; v < thicker.V.rows(); ++v)
    if (thicker.V.row(v).norm() > kRadius + 1.5) thicker.V.row(v) *= (kRadius + 4.0) / thicker.V.row(v).norm();
  refused(thicker, {}, "the mesh is no plate");
}

}  // namespace
}  // namespace calvaria
