// The scene index: picks land where geometry says (distances, positions on the surface, normals,
// barycentric weights), moving an object moves what is picked, layer masks choose what a ray sees,
// closest points work across objects, and queries run while another thread moves an object.
// Tolerances in mm.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/planning/spatial/scene_index.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

constexpr ObjectId kSkull = 7, kSegment = 8, kTemplate = 9, kMarkers = 10;

std::shared_ptr<const SurfaceIndex> indexOf(const TriMesh& mesh) { return std::make_shared<const SurfaceIndex>(mesh); }

Eigen::Isometry3d pose(const Eigen::Vector3d& translation, double degreesAboutZ = 0.0) {
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translate(translation);
  moved.rotate(Eigen::AngleAxisd(degreesAboutZ * EIGEN_PI / 180.0, Eigen::Vector3d::UnitZ()));
  return moved;
}

TEST(SceneIndex, ARayHitsTheNearestObjectWithItsFaceBarycentricPositionAndNormal) {
  SceneIndex index;
  const auto cube = indexOf(testing::cube(10.0));  // [0, 10]³
  index.addMesh(kSkull, cube, layer::kBone);
  index.addMesh(kSegment, cube, layer::kBone, pose(Eigen::Vector3d(30.0, 0.0, 0.0)));  // the same BVH, moved
  const auto hit = index.pick(Eigen::Vector3d(-20.0, 3.0, 4.0), Eigen::Vector3d(2.0, 0.0, 0.0));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->object, kSkull);
  EXPECT_NEAR(hit->distance, 20.0, 1e-5);
  EXPECT_NEAR((hit->position - Eigen::Vector3d(0.0, 3.0, 4.0)).norm(), 0.0, 1e-5);
  EXPECT_NEAR((hit->normal - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm(), 0.0, 1e-9);
  // The barycentric weights rebuild the position from the face's corners.
  const TriMesh& mesh = cube->mesh();
  Eigen::Vector3d rebuilt = Eigen::Vector3d::Zero();
  for (int corner = 0; corner < 3; ++corner) rebuilt += hit->barycentric(corner) * mesh.V.row(mesh.F(hit->element, corner)).transpose();
  EXPECT_NEAR((rebuilt - hit->position).norm(), 0.0, 1e-9);
  EXPECT_NEAR(hit->barycentric.sum(), 1.0, 1e-12);
  // From the far side the moved copy is met first, its face at x = 40.
  const auto back = index.pick(Eigen::Vector3d(100.0, 5.0, 5.0), Eigen::Vector3d(-1.0, 0.0, 0.0));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->object, kSegment);
  EXPECT_NEAR(back->position.x(), 40.0, 1e-5);
  EXPECT_NEAR(back->normal.x(), 1.0, 1e-9);
  // Nothing in the way, or too short a ray: no hit.
  EXPECT_FALSE(index.pick(Eigen::Vector3d(-20.0, 50.0, 4.0), Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(index.pick(Eigen::Vector3d(-20.0, 3.0, 4.0), Eigen::Vector3d::UnitX(), layer::kAll, 19.0));
}

TEST(SceneIndex, MovingAnObjectMovesWhatIsPickedAndItsNormals) {
  SceneIndex index;
  index.addMesh(kSegment, indexOf(testing::cube(10.0)), layer::kBone);
  // 90° about z, then 10 mm along x: the cube now spans x in [0, 10], y in [0, 10] rotated → [-10, 0] + 10.
  index.setPose(kSegment, pose(Eigen::Vector3d(10.0, 0.0, 0.0), 90.0));
  const auto hit = index.pick(Eigen::Vector3d(5.0, -20.0, 5.0), Eigen::Vector3d::UnitY());
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->position.y(), 0.0, 1e-5);
  EXPECT_NEAR((hit->normal - Eigen::Vector3d(0.0, -1.0, 0.0)).norm(), 0.0, 1e-6);
  index.setPose(kSegment, pose(Eigen::Vector3d(0.0, 0.0, 25.0)));
  EXPECT_FALSE(index.pick(Eigen::Vector3d(5.0, -20.0, 5.0), Eigen::Vector3d::UnitY()));
  const auto lifted = index.pick(Eigen::Vector3d(5.0, -20.0, 30.0), Eigen::Vector3d::UnitY());
  ASSERT_TRUE(lifted);
  EXPECT_NEAR(lifted->position.z(), 30.0, 1e-5);
}

TEST(SceneIndex, LayerMasksLetARayPassThroughTheTemplateOrSeeOnlyMarkers) {
  SceneIndex index;
  index.addMesh(kSkull, indexOf(testing::cube(10.0)), layer::kBone);
  index.addMesh(kTemplate, indexOf(sphereMesh(Eigen::Vector3d(5.0, 5.0, 5.0), 12.0, 32, 64)), layer::kTemplate);
  index.addSpheres(kMarkers, {PickSphere{Eigen::Vector3d(-30.0, 5.0, 5.0), 2.0}, PickSphere{Eigen::Vector3d(-30.0, 50.0, 5.0), 2.0}},
                   layer::kMarker);
  const Eigen::Vector3d origin(-50.0, 5.0, 5.0), along = Eigen::Vector3d::UnitX();
  const auto everything = index.pick(origin, along);
  ASSERT_TRUE(everything);
  EXPECT_EQ(everything->object, kMarkers);
  EXPECT_EQ(everything->element, 0);
  EXPECT_NEAR(everything->position.x(), -32.0, 1e-4);
  EXPECT_NEAR(everything->normal.x(), -1.0, 1e-4);
  const auto bone = index.pick(origin, along, layer::kBone);
  ASSERT_TRUE(bone);
  EXPECT_EQ(bone->object, kSkull);
  EXPECT_NEAR(bone->position.x(), 0.0, 1e-5);
  const auto boneOrTemplate = index.pick(origin, along, layer::kBone | layer::kTemplate);
  ASSERT_TRUE(boneOrTemplate);
  EXPECT_EQ(boneOrTemplate->object, kTemplate);
  EXPECT_NEAR(boneOrTemplate->position.x(), 5.0 - 12.0, 0.05);  // the faceted sphere's surface
  EXPECT_FALSE(index.pick(Eigen::Vector3d(-50.0, 50.0, 5.0), along, layer::kBone));
  const auto marker = index.pick(Eigen::Vector3d(-50.0, 50.0, 5.0), along, layer::kMarker);
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->element, 1);
}

TEST(SceneIndex, TheClosestPointIsFoundAcrossMovedObjectsOnTheLayersAsked) {
  SceneIndex index;
  const auto cube = indexOf(testing::cube(10.0));
  index.addMesh(kSkull, cube, layer::kBone);
  index.addMesh(kSegment, cube, layer::kBone, pose(Eigen::Vector3d(0.0, 0.0, 40.0), 45.0));
  index.addMesh(kTemplate, indexOf(sphereMesh(Eigen::Vector3d(5.0, 5.0, 30.0), 3.0, 16, 32)), layer::kTemplate);
  const auto nearest = index.closestPoint(Eigen::Vector3d(0.0, 0.0, 36.0), layer::kBone);
  ASSERT_TRUE(nearest);
  EXPECT_EQ(nearest->object, kSegment);
  EXPECT_NEAR(nearest->distance, 4.0, 1e-9);  // straight below to the rotated cube's bottom corner at the origin's column
  EXPECT_NEAR((nearest->position - Eigen::Vector3d(0.0, 0.0, 40.0)).norm(), 0.0, 1e-9);
  const auto onTemplate = index.closestPoint(Eigen::Vector3d(5.0, 5.0, 20.0), layer::kTemplate);
  ASSERT_TRUE(onTemplate);
  EXPECT_EQ(onTemplate->object, kTemplate);
  EXPECT_NEAR(onTemplate->distance, 7.0, 0.05);
  EXPECT_FALSE(index.closestPoint(Eigen::Vector3d(0.0, 0.0, 36.0), layer::kBone, 3.0));
}

TEST(SceneIndex, QueriesFromManyThreadsRunWhileAnotherThreadMovesAnObject) {
  SceneIndex index;
  index.addMesh(kSkull, indexOf(testing::sphericalShell(50.0, 44.0, 48, 96)), layer::kBone);
  index.addMesh(kSegment, indexOf(testing::cube(10.0)), layer::kBone, pose(Eigen::Vector3d(100.0, 0.0, 0.0)));
  std::atomic<bool> stop = false;
  std::atomic<int> wrong = 0, picks = 0;
  std::vector<std::thread> pickers;
  for (int t = 0; t < 4; ++t)
    pickers.emplace_back([&] {
      while (!stop) {
        // Aimed at the skull's outer surface, which never moves: the hit is always 50 mm out.
        const auto hit = index.pick(Eigen::Vector3d(0.0, -200.0, 0.0), Eigen::Vector3d::UnitY(), layer::kBone);
        if (!hit || hit->object != kSkull || std::abs(hit->position.norm() - 50.0) > 0.1) ++wrong;
        ++picks;
      }
    });
  for (int step = 0; step < 2000; ++step) index.setPose(kSegment, pose(Eigen::Vector3d(100.0 + step % 10, 0.0, 0.0), step % 360));
  stop = true;
  for (std::thread& picker : pickers) picker.join();
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(picks, 0);
}

TEST(SceneIndex, BadPosesAndUnknownObjectsAreRefusedByName) {
  SceneIndex index;
  index.addMesh(kSkull, indexOf(testing::cube(10.0)), layer::kBone);
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 2.0;
  EXPECT_THROW(index.setPose(kSkull, scaled), Error);
  Eigen::Isometry3d notANumber = Eigen::Isometry3d::Identity();
  notANumber.translation().x() = std::nan("");
  EXPECT_THROW(index.setPose(kSkull, notANumber), Error);
  try {
    index.setPose(99, Eigen::Isometry3d::Identity());
    FAIL() << "an unknown object was moved";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("99"), std::string::npos) << error.what();
  }
  EXPECT_THROW(index.addSpheres(kMarkers, {PickSphere{Eigen::Vector3d::Zero(), -1.0}}, layer::kMarker), Error);
  EXPECT_FALSE(index.pick(Eigen::Vector3d(std::nan(""), 0.0, 0.0), Eigen::Vector3d::UnitX()));
  index.remove(kSkull);
  EXPECT_FALSE(index.contains(kSkull));
  EXPECT_FALSE(index.pick(Eigen::Vector3d(-20.0, 3.0, 4.0), Eigen::Vector3d::UnitX()));
}

}  // namespace
}  // namespace calvaria
