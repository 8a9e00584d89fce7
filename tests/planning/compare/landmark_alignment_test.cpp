// Landmark alignment: a known rigid motion is recovered from three or more pairs (exactly without
// noise, to within the noise with it); too few pairs, pairs on one line and files that do not pair
// up are refused by name. Slicer's RAS markups come in as LPS.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/compare/landmark_alignment.hpp"

namespace calvaria {
namespace {

RigidMotion knownMotion() {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, -0.5, 0.8).normalized()).toRotationMatrix();
  m.translation = {12.0, -4.0, 30.0};
  return m;
}

LandmarkPairs skullLandmarks(const RigidMotion& m) {
  LandmarkPairs pairs;
  pairs.onA.resize(4, 3);
  pairs.onA << 0, -95, 10,  // nasion
      70, 0, 0,             // left porion
      -70, 0, 0,            // right porion
      0, 10, 90;            // vertex
  pairs.onB = moved(pairs.onA, m);
  return pairs;
}

TEST(LandmarkAlignment, RecoversAKnownMotion) {
  const RigidMotion truth = knownMotion();
  const RigidMotion found = alignLandmarks(skullLandmarks(truth));
  EXPECT_LT((found.rotation - truth.rotation).norm(), 1e-9);
  EXPECT_LT((found.translation - truth.translation).norm(), 1e-9);
  EXPECT_LT(landmarkRmsMm(skullLandmarks(truth), found), 1e-9);
}

TEST(LandmarkAlignment, PicksWithinAMillimetrePlaceAWithinTheirError) {
  LandmarkPairs pairs = skullLandmarks(knownMotion());
  Eigen::MatrixX3d noise(4, 3);
  noise << 0.5, -0.3, 0.2, -0.4, 0.6, 0.1, 0.3, 0.2, -0.5, -0.2, -0.4, 0.6;
  pairs.onB += noise;
  const RigidMotion found = alignLandmarks(pairs);
  // Every point of a 100 mm skull lands within about the picks' error.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, -95, 10), Eigen::Vector3d(70, 0, 0), Eigen::Vector3d(0, 0, 100)})
    EXPECT_LT((found.apply(p) - knownMotion().apply(p)).norm(), 1.0);
}

TEST(LandmarkAlignment, RefusesTooFewPairsAndPointsOnOneLine) {
  LandmarkPairs two;
  two.onA = Eigen::MatrixX3d::Random(2, 3) * 50;
  two.onB = two.onA;
  EXPECT_THROW(alignLandmarks(two), Error);
  LandmarkPairs line;
  line.onA.resize(4, 3);
  line.onA << 0, 0, 0, 10, 0, 0, 20, 0, 0, 30, 0.1, 0;
  line.onB = line.onA;
  try {
    alignLandmarks(line);
    FAIL() << "points on one line were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("one line"), std::string::npos) << e.what();
  }
}

TEST(LandmarkAlignment, ReadsSlicerMarkupsInRasAndACsvOfPairs) {
  const auto folder = std::filesystem::temp_directory_path() / "calvaria_landmarks_test";
  std::filesystem::create_directories(folder);
  const auto markups = [&](const char* name, const Eigen::MatrixX3d& points, bool ras) {
    std::ofstream out(folder / name);
    out.precision(17);
    out << R"({"markups": [{"type": "Fiducial", "coordinateSystem": ")" << (ras ? "RAS" : "LPS") << R"(", "controlPoints": [)";
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      const double sx = ras ? -1.0 : 1.0;
      out << (i ? "," : "") << R"({"label": "F-)" << i << R"(", "position": [)" << sx * points(i, 0) << "," << sx * points(i, 1) << ","
          << points(i, 2) << "]}";
    }
    out << "]}]}";
  };
  const LandmarkPairs truth = skullLandmarks(knownMotion());
  markups("a.mrk.json", truth.onA, true);
  markups("b.mrk.json", truth.onB, false);
  const LandmarkPairs read = readSlicerLandmarks(folder / "a.mrk.json", folder / "b.mrk.json");
  EXPECT_LT((read.onA - truth.onA).norm(), 1e-9);
  EXPECT_LT((read.onB - truth.onB).norm(), 1e-9);

  {
    std::ofstream csv(folder / "pairs.csv");
    csv.precision(17);
    csv << "ax,ay,az,bx,by,bz\n# nasion first\n";
    for (Eigen::Index i = 0; i < 4; ++i)
      csv << truth.onA(i, 0) << "," << truth.onA(i, 1) << "," << truth.onA(i, 2) << "," << truth.onB(i, 0) << "," << truth.onB(i, 1) << ","
          << truth.onB(i, 2) << "\n";
  }
  EXPECT_LT((readLandmarkCsv(folder / "pairs.csv").onB - truth.onB).norm(), 1e-6);

  markups("short.mrk.json", truth.onA.topRows(3), false);
  EXPECT_THROW(readSlicerLandmarks(folder / "a.mrk.json", folder / "short.mrk.json"), FileError);
  {
    std::ofstream csv(folder / "bad.csv");
    csv << "1,2,3,4,5,6\n1,2,3,4,5\n";
  }
  try {
    readLandmarkCsv(folder / "bad.csv");
    FAIL() << "a short row was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace calvaria
