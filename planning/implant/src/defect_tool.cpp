#include "calvaria/planning/implant/defect_tool.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMinimumRadius = 0.5;  // mm: a wall that leans in further than this closes the tool
constexpr int kOutlineSamples = 1024;   // for the outline's area

}  // namespace

DefectTool::DefectTool(const DefectSpec& spec, const Eigen::Vector3d& axis) : spec_(spec), axis_(axis.normalized()) {
  if (!spec.centre.allFinite() || !axis.allFinite() || axis.norm() == 0.0)
    throw Error("defect: the centre and the axis must be finite numbers");
  if (!(spec.radius > 0.0)) throw Error(fmt::format("defect: the radius must be positive, not {} mm", spec.radius));
  if (!(spec.aspect >= 1.0 && spec.aspect <= 10.0))
    throw Error(fmt::format("defect: the outline's aspect must be from 1 to 10, not {}", spec.aspect));
  if (spec.shape == DefectShape::Sphere && spec.bevelDegrees != 0.0)
    throw Error("defect: a ball-carved defect has no bevel; the bevel is for a cylinder (a saw cut)");
  if (!(std::abs(spec.bevelDegrees) < 80.0))
    throw Error(fmt::format("defect: the bevel must be less than 80 degrees either way, not {}", spec.bevelDegrees));
  if (!(spec.raggedness >= 0.0 && spec.raggedness < 0.5 * spec.radius))
    throw Error(fmt::format("defect: the raggedness must be from 0 to half the radius, not {} mm", spec.raggedness));
  if (!(spec.irregularity >= 0.0 && spec.irregularity <= 0.4))
    throw Error(fmt::format("defect: the irregularity must be from 0 to 0.4, not {}", spec.irregularity));
  u_ = axis_.unitOrthogonal();
  v_ = axis_.cross(u_);
  if (spec.shape == DefectShape::Sphere) {
    lowest_ = -spec.radius;
    highest_ = spec.radius;
  } else {
    lowest_ = -spec.cylinderHalfLength;
    highest_ = spec.cylinderHalfLength;
  }

  // Waves of random phase: a few long ones bend the outline, many short ones roughen the wall.
  std::mt19937 random(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto waves = [&](int count, int minTurns, int maxTurns, double maxPerMm, double total) {
    std::vector<Wave> result;
    double weights = 0.0;
    for (int i = 0; i < count; ++i) {
      const int turns = minTurns + static_cast<int>(unit(random) * (maxTurns - minTurns + 1));
      result.push_back({std::min(turns, maxTurns), maxPerMm * unit(random), kTwoPi * unit(random), 0.5 + unit(random)});
      weights += result.back().amplitude;
    }
    for (Wave& wave : result) wave.amplitude *= total / weights;  // never more than `total` in all
    return result;
  };
  if (spec.irregularity > 0.0) outlineWaves_ = waves(4, 2, 6, 0.0, spec.irregularity);
  if (spec.raggedness > 0.0) {
    const int fine = std::clamp(static_cast<int>(kTwoPi * spec.radius / 4.0), 6, 60);  // wiggles about 4 mm long
    wallWaves_ = waves(8, 3, fine, kTwoPi / 4.0, spec.raggedness);
  }
  double area = 0.0;
  for (int k = 0; k < kOutlineSamples; ++k) {
    const double r = outlineAt(kTwoPi * k / kOutlineSamples);
    area += 0.5 * r * r * kTwoPi / kOutlineSamples;
  }
  outlineScale_ = std::sqrt(std::numbers::pi / area) * spec.radius;
}

double DefectTool::outlineAt(double angle) const {
  // An ellipse of unit area about the axis, its long axis at the orientation, then the waves.
  const double phi = angle - spec_.orientationDegrees * std::numbers::pi / 180.0;
  const double a = std::sqrt(spec_.aspect), b = 1.0 / a;
  double r = a * b / std::hypot(b * std::cos(phi), a * std::sin(phi)) / std::sqrt(std::numbers::pi);
  double wander = 0.0;
  for (const Wave& wave : outlineWaves_) wander += wave.amplitude * std::sin(wave.turns * angle + wave.phase);
  return r * (1.0 + wander);
}

double DefectTool::noiseAt(double angle, double height) const {
  double noise = 0.0;
  for (const Wave& wave : wallWaves_) noise += wave.amplitude * std::sin(wave.turns * angle + wave.perMm * height + wave.phase);
  return noise;
}

double DefectTool::radiusAt(double angle, double height) const {
  if (height < lowest_ || height > highest_) return 0.0;
  double r = outlineScale_ * outlineAt(angle);
  if (spec_.shape == DefectShape::Sphere) {
    const double t = height / spec_.radius;
    r *= std::sqrt(std::max(0.0, 1.0 - t * t));
  } else {
    r += height * std::tan(spec_.bevelDegrees * std::numbers::pi / 180.0);
  }
  if (!wallWaves_.empty()) r += noiseAt(angle, height);
  return std::max(r, spec_.shape == DefectShape::Sphere ? 0.0 : kMinimumRadius);
}

bool DefectTool::contains(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d d = point - spec_.centre;
  const double height = axis_.dot(d);
  if (height < lowest_ || height > highest_) return false;
  const double x = u_.dot(d), y = v_.dot(d);
  return std::hypot(x, y) < radiusAt(std::atan2(y, x), height);
}

TriMesh DefectTool::mesh() const {
  // Ring heights: the sphere's at equal latitude steps; a wall's straight along the axis needs only
  // its two ends, a ragged one a ring every cutResolution.
  std::vector<double> heights;
  const double length = highest_ - lowest_;
  if (spec_.shape == DefectShape::Sphere) {
    const int rings = std::max(8, static_cast<int>(std::ceil(std::numbers::pi * spec_.radius / spec_.cutResolution)));
    for (int i = 1; i < rings; ++i) heights.push_back(-spec_.radius * std::cos(std::numbers::pi * i / rings));
  } else {
    const int steps = wallWaves_.empty() ? 1 : std::max(1, static_cast<int>(std::ceil(length / spec_.cutResolution)));
    for (int i = 0; i <= steps; ++i) heights.push_back(lowest_ + length * i / steps);
  }
  double widest = 0.0;
  for (double h : heights)
    for (int k = 0; k < 64; ++k) widest = std::max(widest, radiusAt(kTwoPi * k / 64, h));
  const int segments = std::max(48, static_cast<int>(std::ceil(kTwoPi * widest / spec_.cutResolution)));

  const auto rings = static_cast<Eigen::Index>(heights.size());
  TriMesh mesh;
  mesh.V.resize(rings * segments + 2, 3);
  for (Eigen::Index i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double angle = kTwoPi * j / segments;
      const double r = radiusAt(angle, heights[static_cast<std::size_t>(i)]);
      mesh.V.row(i * segments + j) =
          (spec_.centre + heights[static_cast<std::size_t>(i)] * axis_ + r * (std::cos(angle) * u_ + std::sin(angle) * v_)).transpose();
    }
  const int bottom = static_cast<int>(rings * segments), top = bottom + 1;
  mesh.V.row(bottom) = (spec_.centre + lowest_ * axis_).transpose();
  mesh.V.row(top) = (spec_.centre + highest_ * axis_).transpose();
  std::vector<int> faces;
  auto at = [segments](Eigen::Index ring, int j) { return static_cast<int>(ring * segments + (j % segments)); };
  for (Eigen::Index i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      faces.insert(faces.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      faces.insert(faces.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (int j = 0; j < segments; ++j) {
    faces.insert(faces.end(), {bottom, at(0, j + 1), at(0, j)});
    faces.insert(faces.end(), {top, at(rings - 1, j), at(rings - 1, j + 1)});
  }
  mesh.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(faces.data(), static_cast<Eigen::Index>(faces.size() / 3), 3);
  return mesh;
}

Eigen::Vector3d defectAxis(const TriMesh& skull, const Eigen::Vector3d& centre, double reach) {
  // The area-weighted normals of the vertices within `reach` that face the same way as the closest
  // vertex: the inner table, a few mm below and facing the other way, does not cancel the outer one.
  const Eigen::MatrixX3d normals = vertexNormals(skull);
  Eigen::Index closest = 0;
  (skull.V.rowwise() - centre.transpose()).rowwise().squaredNorm().minCoeff(&closest);
  const Eigen::Vector3d reference = normals.row(closest);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index v = 0; v < skull.V.rows(); ++v) {
    if ((skull.V.row(v).transpose() - centre).squaredNorm() > reach * reach) continue;
    if (normals.row(v).dot(reference) > 0.0) sum += normals.row(v).transpose();
  }
  return sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : reference;
}

}  // namespace calvaria
