#include "calvaria/planning/compare/landmark_alignment.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/number_table.hpp"

namespace calvaria {
namespace {

// Points whose spread across their main line is below this (mm) are taken as on one line.
constexpr double kCollinearMm = 0.5;

Eigen::MatrixX3d slicerPoints(const std::filesystem::path& file) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(readFileBytes(file));
  } catch (const nlohmann::json::exception& e) {
    throw FileError(file, std::string("not a 3D Slicer markup file: ") + e.what());
  }
  std::vector<Eigen::Vector3d> points;
  try {
    for (const auto& markup : document.at("markups")) {
      const std::string system = markup.value("coordinateSystem", "LPS");
      if (system != "LPS" && system != "RAS") throw FileError(file, "unknown coordinate system '" + system + "' (expected LPS or RAS)");
      for (const auto& point : markup.at("controlPoints")) {
        const auto& position = point.at("position");
        Eigen::Vector3d p(position.at(0).get<double>(), position.at(1).get<double>(), position.at(2).get<double>());
        if (!p.allFinite()) throw FileError(file, "a control point has a non-finite coordinate");
        if (system == "RAS") p.head<2>() = -p.head<2>();
        points.push_back(p);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw FileError(file, std::string("not a 3D Slicer markup file: ") + e.what());
  }
  Eigen::MatrixX3d rows(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) rows.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return rows;
}

}  // namespace

RigidMotion alignLandmarks(const LandmarkPairs& pairs) {
  const Eigen::Index n = pairs.onA.rows();
  if (n != pairs.onB.rows()) throw Error(fmt::format("the landmarks do not pair up: {} on A, {} on B", n, pairs.onB.rows()));
  if (n < 3) throw Error(fmt::format("an alignment by landmarks needs at least 3 pairs, got {}", n));
  const Eigen::RowVector3d meanA = pairs.onA.colwise().mean(), meanB = pairs.onB.colwise().mean();
  const Eigen::MatrixX3d a = pairs.onA.rowwise() - meanA, b = pairs.onB.rowwise() - meanB;
  for (const Eigen::MatrixX3d* side : {&a, &b}) {
    const Eigen::JacobiSVD<Eigen::MatrixX3d> spread(*side);
    if (spread.singularValues()[1] / std::sqrt(double(n)) < kCollinearMm)
      throw Error(fmt::format("the landmarks on {} lie on one line: the rotation about it is not fixed (pick a point off it)", side == &a ? "A" : "B"));
  }
  // Kabsch: the rotation maximising the correlation of the centred pairs, kept proper.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a.transpose() * b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  RigidMotion motion;
  motion.rotation = svd.matrixV() * d * svd.matrixU().transpose();
  motion.translation = meanB.transpose() - motion.rotation * meanA.transpose();
  return motion;
}

double landmarkRmsMm(const LandmarkPairs& pairs, const RigidMotion& motion) {
  if (pairs.onA.rows() == 0) return 0.0;
  return std::sqrt((moved(pairs.onA, motion) - pairs.onB).rowwise().squaredNorm().mean());
}

LandmarkPairs readLandmarkCsv(const std::filesystem::path& file) {
  const std::vector<std::vector<double>> rows = readNumberTable(file, 6);
  LandmarkPairs pairs;
  pairs.onA.resize(static_cast<Eigen::Index>(rows.size()), 3);
  pairs.onB.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    pairs.onA.row(r) << rows[i][0], rows[i][1], rows[i][2];
    pairs.onB.row(r) << rows[i][3], rows[i][4], rows[i][5];
  }
  if (rows.size() < 3) throw FileError(file, fmt::format("an alignment by landmarks needs at least 3 pairs, the file has {}", rows.size()));
  return pairs;
}

LandmarkPairs readSlicerLandmarks(const std::filesystem::path& onA, const std::filesystem::path& onB) {
  LandmarkPairs pairs{slicerPoints(onA), slicerPoints(onB)};
  if (pairs.onA.rows() != pairs.onB.rows())
    throw FileError(onB, fmt::format("has {} control points, {} has {}: the landmarks must pair up", pairs.onB.rows(), onA.string(), pairs.onA.rows()));
  if (pairs.onA.rows() < 3) throw FileError(onA, fmt::format("an alignment by landmarks needs at least 3 points, the file has {}", pairs.onA.rows()));
  return pairs;
}

LandmarkPairs readLandmarks(const std::string& argument) {
  const auto comma = argument.find(',');
  if (comma == std::string::npos) return readLandmarkCsv(argument);
  return readSlicerLandmarks(argument.substr(0, comma), argument.substr(comma + 1));
}

}  // namespace calvaria
