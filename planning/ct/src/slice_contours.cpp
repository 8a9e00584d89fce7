#include "calvaria/planning/ct/slice_contours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/plane_section.hpp"

namespace calvaria {

std::size_t ContourSet::contourCount() const {
  std::size_t count = 0;
  for (const ContourSlice& slice : slices) count += slice.contours.size();
  return count;
}

std::vector<std::vector<Eigen::Vector3d>> ContourSet::polylines() const {
  std::vector<std::vector<Eigen::Vector3d>> lines;
  for (const ContourSlice& slice : slices)
    for (const Contour2d& contour : slice.contours) {
      std::vector<Eigen::Vector3d>& line = lines.emplace_back();
      line.reserve(contour.size());
      for (const Eigen::Vector2d& p : contour) line.push_back(slice.frame.lift(p));
    }
  return lines;
}

double signedArea(const Contour2d& contour) {
  double twice = 0.0;
  for (std::size_t i = 0, n = contour.size(); i < n; ++i) {
    const Eigen::Vector2d& a = contour[i];
    const Eigen::Vector2d& b = contour[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

double perimeter(const Contour2d& contour) {
  double length = 0.0;
  for (std::size_t i = 0, n = contour.size(); i < n; ++i) length += (contour[(i + 1) % n] - contour[i]).norm();
  return length;
}

bool contains(const Contour2d& contour, const Eigen::Vector2d& point) {
  bool inside = false;
  for (std::size_t i = 0, n = contour.size(), j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = contour[i];
    const Eigen::Vector2d& b = contour[j];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

int axialVoxelAxis(const Volume& volume) {
  int best = 2;
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(volume.direction(2, axis)) > std::abs(volume.direction(2, best))) best = axis;
  return best;
}

namespace {

// Marching squares over one slice's W × H values, padded by a ring of "outside" so that bone touching
// the volume's edge is closed there. Crossing points are keyed by the grid edge they lie on: each is
// the start of exactly one segment and the end of exactly one, so following `next` walks a contour.
class MarchingSquares {
 public:
  MarchingSquares(int width, int height)
      : width_(width), height_(height),
        horizontalCount_(static_cast<std::size_t>(width + 1) * static_cast<std::size_t>(height + 2)),
        next_(horizontalCount_ + static_cast<std::size_t>(width + 2) * static_cast<std::size_t>(height + 1), -1),
        point_(next_.size()) {}

  std::vector<Contour2d> contours(const std::vector<float>& values, double threshold, double stepX, double stepY) {
    for (const long id : touched_) next_[static_cast<std::size_t>(id)] = -1;
    touched_.clear();
    const auto value = [&](int p, int q) -> double {
      if (p < 0 || q < 0 || p >= width_ || q >= height_) return -std::numeric_limits<double>::infinity();
      return values[static_cast<std::size_t>(q) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(p)];
    };
    for (int q = -1; q < height_; ++q)
      for (int p = -1; p < width_; ++p) {
        const int cp[4] = {p, p + 1, p + 1, p};
        const int cq[4] = {q, q, q + 1, q + 1};
        double v[4];
        bool in[4];
        for (int c = 0; c < 4; ++c) {
          v[c] = value(cp[c], cq[c]);
          in[c] = v[c] > threshold;
        }
        if (in[0] == in[1] && in[1] == in[2] && in[2] == in[3]) continue;
        const long edge[4] = {horizontalId(p, q), verticalId(p + 1, q), horizontalId(p, q + 1), verticalId(p, q)};
        const bool saddle = in[0] == in[2] && in[1] == in[3];
        const bool separated = saddle && 0.25 * (v[0] + v[1] + v[2] + v[3]) <= threshold;
        for (int k = 0; k < 4; ++k) {
          if (!in[k] || in[(k + 1) % 4]) continue;  // not an edge the contour leaves the bone by
          int end = -1;
          for (int step = 1; step < 4 && end < 0; ++step) {
            const int j = separated ? (k + 4 - step) % 4 : (k + step) % 4;
            if (!in[j] && in[(j + 1) % 4]) end = j;
          }
          for (const int e : {k, end}) {
            const int a = e, b = (e + 1) % 4;
            point_[static_cast<std::size_t>(edge[e])] =
                crossing(cp[a], cq[a], v[a], cp[b], cq[b], v[b], threshold, stepX, stepY);
          }
          next_[static_cast<std::size_t>(edge[k])] = edge[end];
          touched_.push_back(edge[k]);
        }
      }
    std::vector<Contour2d> result;
    for (const long start : touched_) {
      if (next_[static_cast<std::size_t>(start)] < 0) continue;  // walked already
      Contour2d& contour = result.emplace_back();
      for (long id = start; next_[static_cast<std::size_t>(id)] >= 0;) {
        contour.push_back(point_[static_cast<std::size_t>(id)]);
        const long following = next_[static_cast<std::size_t>(id)];
        next_[static_cast<std::size_t>(id)] = -1;
        id = following;
      }
    }
    touched_.clear();
    return result;
  }

 private:
  long horizontalId(int p, int q) const { return static_cast<long>(q + 1) * (width_ + 1) + (p + 1); }
  long verticalId(int p, int q) const {
    return static_cast<long>(horizontalCount_) + static_cast<long>(q + 1) * (width_ + 2) + (p + 1);
  }
  static Eigen::Vector2d crossing(int pa, int qa, double va, int pb, int qb, double vb, double threshold,
                                  double stepX, double stepY) {
    double t = 0.5;
    if (!std::isfinite(va)) t = 1.0;  // the padding: the crossing sits on the last bone voxel
    else if (!std::isfinite(vb)) t = 0.0;
    else t = (threshold - va) / (vb - va);
    return {stepX * (pa + t * (pb - pa)), stepY * (qa + t * (qb - qa))};
  }

  int width_, height_;
  std::size_t horizontalCount_;
  std::vector<long> next_;
  std::vector<Eigen::Vector2d> point_;
  std::vector<long> touched_;
};

// How many other contours of the slice enclose this one (tested at its first point).
int nestingDepth(const std::vector<Contour2d>& contours, std::size_t which) {
  int depth = 0;
  for (std::size_t other = 0; other < contours.size(); ++other)
    if (other != which && !contours[other].empty() && contains(contours[other], contours[which].front())) ++depth;
  return depth;
}

}  // namespace

ContourSet contoursFromVolume(const Volume& volume, const VolumeContourOptions& options) {
  if (!std::isfinite(options.threshold)) throw Error("the contour threshold must be a finite number");
  if (options.sliceStride < 1) throw Error("the slice stride must be at least 1");
  const int axis = options.sliceAxis.value_or(axialVoxelAxis(volume));
  if (axis < 0 || axis > 2) throw Error("the slice axis must be 0, 1 or 2 (i, j or k)");
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const int width = volume.size[static_cast<std::size_t>(b)], height = volume.size[static_cast<std::size_t>(c)];
  ContourSet set;
  set.normal = volume.direction.col(b).cross(volume.direction.col(c));
  MarchingSquares squares(width, height);
  std::vector<float> values(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int s = 0; s < volume.size[static_cast<std::size_t>(axis)]; s += options.sliceStride) {
    int ijk[3] = {0, 0, 0};
    ijk[axis] = s;
    for (int q = 0; q < height; ++q)
      for (int p = 0; p < width; ++p) {
        ijk[b] = p;
        ijk[c] = q;
        values[static_cast<std::size_t>(q) * static_cast<std::size_t>(width) + static_cast<std::size_t>(p)] =
            static_cast<float>(volume.value(ijk[0], ijk[1], ijk[2]));
      }
    ContourSlice slice;
    Eigen::Vector3d corner = Eigen::Vector3d::Zero();
    corner[axis] = s;
    slice.frame.origin = volume.position(corner);
    slice.frame.u = volume.direction.col(b);
    slice.frame.v = volume.direction.col(c);
    slice.position = slice.frame.origin.dot(set.normal);
    slice.contours = squares.contours(values, options.threshold, volume.spacing[b], volume.spacing[c]);
    set.slices.push_back(std::move(slice));
  }
  std::sort(set.slices.begin(), set.slices.end(),
            [](const ContourSlice& x, const ContourSlice& y) { return x.position < y.position; });
  return set;
}

ContourSet contoursFromMesh(const TriMesh& mesh, const MeshContourOptions& options) {
  if (mesh.F.rows() == 0) throw Error("the mesh has no triangles to slice");
  if (!(options.spacingMm > 0.0) || !std::isfinite(options.spacingMm)) throw Error("the slice spacing must be above 0 mm");
  if (!(options.normal.norm() > 0.0) || !options.normal.allFinite()) throw Error("the slice normal must be a non-zero vector");
  ContourSet set;
  set.normal = options.normal.normalized();
  // u: the in-plane direction nearest the patient's left (or posterior for slices across L-R).
  Eigen::Vector3d u = Eigen::Vector3d::UnitX() - set.normal.x() * set.normal;
  if (u.norm() < 0.1) u = Eigen::Vector3d::UnitY() - set.normal.y() * set.normal;
  u.normalize();
  const Eigen::Vector3d v = set.normal.cross(u);
  const Eigen::VectorXd heights = mesh.V * set.normal;
  const double lowest = heights.minCoeff(), highest = heights.maxCoeff();
  for (double position = lowest + 0.5 * options.spacingMm; position < highest; position += options.spacingMm) {
    ContourSlice slice;
    slice.position = position;
    slice.frame.origin = position * set.normal;
    slice.frame.u = u;
    slice.frame.v = v;
    const PlaneSection section = planeSection(mesh, Plane{slice.frame.origin, set.normal});
    for (const SectionCurve& curve : section.curves) {
      if (!curve.closed || curve.points.size() < 3) continue;
      Contour2d& contour = slice.contours.emplace_back();
      for (const Eigen::Vector3d& p : curve.points) contour.push_back(slice.frame.project(p));
    }
    for (std::size_t i = 0; i < slice.contours.size(); ++i) {
      const bool counterClockwise = signedArea(slice.contours[i]) > 0.0;
      if (counterClockwise != (nestingDepth(slice.contours, i) % 2 == 0))
        std::reverse(slice.contours[i].begin(), slice.contours[i].end());
    }
    set.slices.push_back(std::move(slice));
  }
  return set;
}

}  // namespace calvaria
