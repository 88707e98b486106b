#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <nanoflann.hpp>

namespace vantage {

// A nanoflann kd-tree over a vector of points it does not own: the vector must outlive the tree and not change.
class PointKdTree {
 public:
  // Larger leaves build faster and search a little slower; 16 suits ICP's millions of queries.
  explicit PointKdTree(const std::vector<Eigen::Vector3d>& points, std::size_t leaf_size = 16);
  // The tree points at its own adaptor, so it must stay where it was built.
  PointKdTree(const PointKdTree&) = delete;
  PointKdTree& operator=(const PointKdTree&) = delete;

  // The nearest point within `max_distance_m`, or false when there is none (the bound prunes the search early).
  bool Nearest(const Eigen::Vector3d& query, double max_distance_m, std::uint32_t& index, double& distance_m) const;
  // The k nearest points (fewer if the cloud is smaller), nearest first.
  std::size_t KNearest(const Eigen::Vector3d& query, std::size_t k, std::uint32_t* indices,
                       double* squared_distances) const;

  const std::vector<Eigen::Vector3d>& points() const { return adaptor_.points; }

 private:
  struct Adaptor {
    const std::vector<Eigen::Vector3d>& points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t index, std::size_t dim) const { return points[index][static_cast<int>(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 3, std::uint32_t>;

  Adaptor adaptor_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace vantage
