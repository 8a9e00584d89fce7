// The 2D slice views' geometry: a plane's points to a view's pixels and back, and the patient
// directions its edges are labelled with.
#include <gtest/gtest.h>

#include "calvaria/interaction/slice_scene.hpp"

namespace calvaria::interaction {
namespace {

Volume grid() {
  Volume volume;
  volume.size = {100, 80, 60};
  volume.spacing = Eigen::Vector3d(0.5, 0.5, 1.0);
  volume.origin = Eigen::Vector3d(-20.0, 30.0, 100.0);
  return volume;
}

TEST(SliceView, PixelsAndPointsAreInverseAndTheCornersAreThePlanesExtent) {
  const glm::vec4 rectangle(10.0f, 20.0f, 210.0f, 140.0f);
  for (const SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
    const SlicePlane plane = middleSlice(grid(), axis);
    // The rectangle's top-left corner is the plane's (-w, -h) corner, its bottom-right (+w, +h).
    const glm::vec2 topLeft = pixelOfPoint(plane, rectangle, plane.point(-plane.halfWidthMm, -plane.halfHeightMm));
    const glm::vec2 bottomRight = pixelOfPoint(plane, rectangle, plane.point(plane.halfWidthMm, plane.halfHeightMm));
    EXPECT_NEAR(topLeft.x, 10.0f, 1e-3f);
    EXPECT_NEAR(topLeft.y, 20.0f, 1e-3f);
    EXPECT_NEAR(bottomRight.x, 210.0f, 1e-3f);
    EXPECT_NEAR(bottomRight.y, 140.0f, 1e-3f);
    const glm::vec2 pixel(57.25f, 101.5f);
    const Eigen::Vector3d point = pointOfPixel(plane, rectangle, pixel);
    EXPECT_NEAR((point - plane.centre).dot(plane.normal()), 0.0, 1e-9) << "the point lies on the plane";
    const glm::vec2 back = pixelOfPoint(plane, rectangle, point);
    EXPECT_NEAR(back.x, pixel.x, 1e-3f);
    EXPECT_NEAR(back.y, pixel.y, 1e-3f);
    // A point off the plane maps to the pixel of its projection.
    const glm::vec2 off = pixelOfPoint(plane, rectangle, point + 7.0 * plane.normal());
    EXPECT_NEAR(off.x, pixel.x, 1e-3f);
    EXPECT_NEAR(off.y, pixel.y, 1e-3f);
  }
}

TEST(SliceView, EdgesAreLabelledAsARadiologistReadsThem) {
  // Axial from the feet: the patient's right on the left, anterior at the top.
  const SlicePlane axial = middleSlice(grid(), SliceAxis::Axial);
  EXPECT_EQ(patientDirectionLetter(-axial.right), 'R');
  EXPECT_EQ(patientDirectionLetter(axial.right), 'L');
  EXPECT_EQ(patientDirectionLetter(-axial.down), 'A');
  EXPECT_EQ(patientDirectionLetter(axial.down), 'P');
  // Coronal from the front: superior at the top; sagittal from the left: anterior on the left.
  EXPECT_EQ(patientDirectionLetter(-middleSlice(grid(), SliceAxis::Coronal).down), 'S');
  EXPECT_EQ(patientDirectionLetter(middleSlice(grid(), SliceAxis::Coronal).down), 'I');
  EXPECT_EQ(patientDirectionLetter(-middleSlice(grid(), SliceAxis::Sagittal).right), 'A');
  // An oblique direction takes the letter of its largest component.
  EXPECT_EQ(patientDirectionLetter(Eigen::Vector3d(0.3, -0.2, -0.9)), 'I');
  EXPECT_EQ(patientDirectionLetter(Eigen::Vector3d(-0.7, 0.6, 0.1)), 'R');
}

}  // namespace
}  // namespace calvaria::interaction
