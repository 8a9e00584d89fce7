// Slice contours, the outer-contour filter and internal-loop removal on shapes whose outlines are known.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/ct/internal_loops.hpp"
#include "calvaria/planning/ct/outer_contour_filter.hpp"
#include "calvaria/planning/ct/slice_contours.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"

namespace calvaria {
namespace {

constexpr double kPi = std::numbers::pi;

VolumeContourOptions maskContours() {
  VolumeContourOptions options;
  options.threshold = kMaskThreshold;
  return options;
}

// A uint8 mask of `size` voxels at `spacing`, voxel (i, j, k) set where inside(position) holds.
template <class Inside>
Volume maskVolume(const std::array<int, 3>& size, const Eigen::Vector3d& spacing, const Eigen::Matrix3d& direction, Inside&& inside) {
  Volume v;
  v.size = size;
  v.spacing = spacing;
  v.direction = direction;
  v.origin = -(direction * Eigen::Vector3d(0.5 * (size[0] - 1) * spacing.x(), 0.5 * (size[1] - 1) * spacing.y(), 0.0));
  v.type = ScalarType::UInt8;
  v.data.assign(v.voxelCount(), std::byte{0});
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i)
        if (inside(v.position(Eigen::Vector3d(i, j, k)))) v.data[v.index(i, j, k)] = std::byte{1};
  return v;
}

// An annulus about the z axis (radii 34 and 40 mm) in every slice, optionally with an opening of
// `gapDegrees` towards +x.
Volume ringVolume(double gapDegrees, const Eigen::Matrix3d& direction = Eigen::Matrix3d::Identity()) {
  return maskVolume({110, 100, 6}, {0.8, 0.9, 1.0}, direction, [&](const Eigen::Vector3d& p) {
    const double r = std::hypot(p.x(), p.y());
    const double angle = std::abs(std::atan2(p.y(), p.x())) * 180.0 / kPi;
    return r >= 34.0 && r <= 40.0 && angle >= 0.5 * gapDegrees;
  });
}

TEST(SliceContours, AnAnnulusGivesItsTwoOutlinesOrientedByTheBone) {
  const ContourSet set = contoursFromVolume(ringVolume(0.0), maskContours());
  ASSERT_EQ(set.slices.size(), 6u);
  EXPECT_NEAR(set.normal.z(), 1.0, 1e-12);
  for (const ContourSlice& slice : set.slices) {
    ASSERT_EQ(slice.contours.size(), 2u);
    double outer = std::max(signedArea(slice.contours[0]), signedArea(slice.contours[1]));
    double inner = std::min(signedArea(slice.contours[0]), signedArea(slice.contours[1]));
    // Marching squares cuts the voxel corners: the areas are those of the circles within 2 %.
    EXPECT_NEAR(outer, kPi * 40.0 * 40.0, 0.02 * kPi * 40.0 * 40.0);     // counter-clockwise round the bone
    EXPECT_NEAR(inner, -kPi * 34.0 * 34.0, 0.02 * kPi * 34.0 * 34.0);    // clockwise round the hole
    for (const Contour2d& contour : slice.contours)
      for (const Eigen::Vector2d& p : contour) {
        const double r = slice.frame.lift(p).head<2>().norm();
        EXPECT_TRUE(std::abs(r - 40.0) < 0.9 || std::abs(r - 34.0) < 0.9) << r;
      }
  }
}

TEST(SliceContours, AVolumeStoredUpsideDownReadsTheSameInPatientSpace) {
  Eigen::Matrix3d flipped = Eigen::Matrix3d::Identity();
  flipped(1, 1) = -1.0;  // j runs anterior: a left-handed voxel grid
  const ContourSet set = contoursFromVolume(ringVolume(0.0, flipped), maskContours());
  ASSERT_FALSE(set.slices.empty());
  for (const ContourSlice& slice : set.slices) {
    ASSERT_EQ(slice.contours.size(), 2u);
    // Counter-clockwise about the set's normal still means round the bone.
    for (const Contour2d& c : slice.contours) {
      const bool outer = perimeter(c) > 2.0 * kPi * 37.0;
      EXPECT_EQ(signedArea(c) > 0.0, outer);
    }
    EXPECT_NEAR(std::abs(slice.frame.normal().dot(set.normal)), 1.0, 1e-12);
  }
}

TEST(SliceContours, AMeshReslicedReadsAsAVolumeWould) {
  const TriMesh sphere = sphereMesh(Eigen::Vector3d(5, -3, 100), 50.0, 90, 180);
  const ContourSet set = contoursFromMesh(sphere, {Eigen::Vector3d::UnitZ(), 2.0});
  ASSERT_EQ(set.slices.size(), 50u);
  for (const ContourSlice& slice : set.slices) {
    ASSERT_EQ(slice.contours.size(), 1u);
    const double h = slice.position - 100.0;
    const double radius = std::sqrt(50.0 * 50.0 - h * h);
    EXPECT_GT(signedArea(slice.contours[0]), 0.0);
    EXPECT_NEAR(perimeter(slice.contours[0]), 2.0 * kPi * radius, 0.01 * 2.0 * kPi * radius + 0.5);
  }
  EXPECT_THROW(contoursFromMesh(sphere, {Eigen::Vector3d::Zero(), 1.0}), Error);
  EXPECT_THROW(contoursFromMesh(sphere, {Eigen::Vector3d::UnitZ(), 0.0}), Error);
}

TEST(OuterContourFilter, KeepsTheOuterTableAloneWithAFixedNumberOfPoints) {
  // The annulus, a speck of noise outside it and a small island inside the hole.
  Volume volume = maskVolume({110, 100, 4}, {0.8, 0.9, 1.0}, Eigen::Matrix3d::Identity(), [](const Eigen::Vector3d& p) {
    const double r = std::hypot(p.x(), p.y());
    return (r >= 34.0 && r <= 40.0) || (p - Eigen::Vector3d(-10.0, 5.0, p.z())).norm() < 4.0;
  });
  for (int k = 0; k < 4; ++k) volume.data[volume.index(5, 5, k)] = std::byte{1};  // one voxel: noise
  const OuterContourResult result = filterOuterContours(contoursFromVolume(volume, maskContours()));
  EXPECT_EQ(result.counts.slices, 4);
  EXPECT_EQ(result.counts.contours, 16);
  EXPECT_EQ(result.counts.noiseRemoved, 4);
  EXPECT_EQ(result.counts.innerRemoved, 8);  // the inner table and the island in each slice
  EXPECT_EQ(result.counts.outerContours, 4);
  for (const OuterContour& contour : result.contours) {
    EXPECT_EQ(contour.points.size(), static_cast<std::size_t>(kOuterContourPoints));
    EXPECT_GT(signedArea(contour.points), 0.0);
    for (const Eigen::Vector2d& p : contour.points) EXPECT_NEAR(contour.frame.lift(p).head<2>().norm(), 40.0, 0.9);
  }
}

TEST(InternalLoops, AnOpeningInTheCortexIsBridgedNotFollowedRoundTheInnerTable) {
  // A 4 mm opening (about 6° at 40 mm): variant 1's start and end lie within 5 mm.
  const ContourSet set = contoursFromVolume(ringVolume(6.0), maskContours());
  const Contour2d& c = set.slices[2].contours.at(0);
  const LoopRemoval removal = removeInternalLoops(c);
  ASSERT_EQ(removal.removed.size(), 1u);
  EXPECT_EQ(removal.removed[0].variant, LoopVariant::Restricted);
  EXPECT_LE((removal.removed[0].start - removal.removed[0].end).norm(), 5.0);
  EXPECT_NEAR(removal.removed[0].areaMm2, kPi * 34.0 * 34.0, 0.1 * kPi * 34.0 * 34.0);  // the head's inside
  for (const Eigen::Vector2d& p : removal.contour) EXPECT_GT(set.slices[2].frame.lift(p).head<2>().norm(), 39.0);
  EXPECT_GT(signedArea(removal.contour), 0.9 * kPi * 40.0 * 40.0);
}

TEST(InternalLoops, AWideOpenUIsFoundByItsAngleDiagramAndItsInsideRemoved) {
  // A 100° opening: too wide for variant 1; the cumulative angle diagram turns back on itself.
  const ContourSet set = contoursFromVolume(ringVolume(100.0), maskContours());
  const Contour2d& c = set.slices[2].contours.at(0);
  const LoopRemoval removal = removeInternalLoops(c);
  ASSERT_EQ(removal.removed.size(), 1u);
  EXPECT_EQ(removal.removed[0].variant, LoopVariant::WideOpen);
  const double share = static_cast<double>(removal.removed[0].points) / static_cast<double>(c.size());
  EXPECT_GT(share, 0.35);
  EXPECT_LT(share, 0.65);
  for (const Eigen::Vector2d& p : removal.contour) EXPECT_GT(set.slices[2].frame.lift(p).head<2>().norm(), 39.0);
  // An intact ring has no loop of any variant.
  const ContourSet intact = contoursFromVolume(ringVolume(0.0), maskContours());
  for (const Contour2d& contour : intact.slices[2].contours)
    if (signedArea(contour) > 0.0) {
      EXPECT_TRUE(removeInternalLoops(contour).removed.empty());
    }
}

TEST(InternalLoops, AUserSearchRegionFindsTheLoopWhereTheOthersDoNot) {
  // A 30° opening (about 21 mm): beyond variant 1's distance; switch variant 2 off.
  const ContourSet set = contoursFromVolume(ringVolume(30.0), maskContours());
  const Contour2d& c = set.slices[2].contours.at(0);
  LoopRemovalOptions options;
  options.secondVariant = false;
  EXPECT_TRUE(removeInternalLoops(c, options).removed.empty());
  options.searchCentre = set.slices[2].frame.project(Eigen::Vector3d(38.0, 0.0, set.slices[2].frame.origin.z()));
  options.searchRadiusMm = 14.0;
  const LoopRemoval removal = removeInternalLoops(c, options);
  ASSERT_EQ(removal.removed.size(), 1u);
  EXPECT_EQ(removal.removed[0].variant, LoopVariant::SearchRegion);
  for (const Eigen::Vector2d& p : removal.contour) EXPECT_GT(set.slices[2].frame.lift(p).head<2>().norm(), 39.0);
}

TEST(OuterContourFilter, ASearchBallOnTheSurfaceFindsTheLoopsInEachSliceItMeets) {
  // A 30° opening (about 21 mm) through slices 0-5 (z 0-5 mm).
  OuterContourOptions options;
  options.loops.secondVariant = false;
  const ContourSet set = contoursFromVolume(ringVolume(30.0), maskContours());
  EXPECT_EQ(filterOuterContours(set, options).counts.loopsRemoved[2], 0);
  options.loopSearchCentre = Eigen::Vector3d(38.0, 0.0, 2.5);
  options.loopSearchRadiusMm = 16.0;
  const OuterContourResult result = filterOuterContours(set, options);
  EXPECT_EQ(result.counts.loopsRemoved[2], 6);
  for (const OuterContour& contour : result.contours)
    for (const Eigen::Vector2d& p : contour.points) EXPECT_GT(contour.frame.lift(p).head<2>().norm(), 39.0);
  options.loopSearchCentre = Eigen::Vector3d(38.0, 0.0, 30.0);  // a ball that meets no slice
  EXPECT_EQ(filterOuterContours(set, options).counts.loopsRemoved[2], 0);
}

}  // namespace
}  // namespace calvaria
