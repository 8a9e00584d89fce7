#pragma once
// Internal: nearest-neighbour queries on a point set (nanoflann k-d tree).

#include <nanoflann.hpp>

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace calvaria::detail {

class PointIndex {
 public:
  // The points are copied row by row: a leaf's points then lie together in memory, which halves the
  // time of a search (ICP makes hundreds of thousands).
  explicit PointIndex(const Eigen::MatrixX3d& points) : points_(points), cloud_{points_}, tree_(3, cloud_, {16}) { tree_.buildIndex(); }

  // Index of the closest point and its squared distance.
  std::pair<Eigen::Index, double> closest(const Eigen::Vector3d& query) const {
    std::size_t index = 0;
    double squared = 0.0;
    tree_.knnSearch(query.data(), 1, &index, &squared);
    return {static_cast<Eigen::Index>(index), squared};
  }

  // Indices of the k points nearest the query, nearest first (fewer when the set has fewer).
  std::vector<Eigen::Index> nearest(const Eigen::Vector3d& query, std::size_t k) const {
    std::vector<std::size_t> indices(k);
    std::vector<double> squared(k);
    indices.resize(tree_.knnSearch(query.data(), k, indices.data(), squared.data()));
    return {indices.begin(), indices.end()};
  }

  // Indices of the points within `radius` of the query (the query itself included when it is a point).
  std::vector<Eigen::Index> within(const Eigen::Vector3d& query, double radius) const {
    std::vector<std::pair<std::size_t, double>> matches;
    tree_.radiusSearch(query.data(), radius * radius, matches, nanoflann::SearchParams(32, 0.0f, false));
    std::vector<Eigen::Index> indices;
    indices.reserve(matches.size());
    for (const auto& match : matches) indices.push_back(static_cast<Eigen::Index>(match.first));
    return indices;
  }

 private:
  using RowPoints = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  struct Cloud {
    const RowPoints& points;
    std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(points.rows()); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const {
      return points(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::size_t>;

  RowPoints points_;
  Cloud cloud_;
  Tree tree_;
};

}  // namespace calvaria::detail
