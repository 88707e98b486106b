#include "vantage/geometry/kdtree.hpp"

#include <cmath>

namespace vantage {
namespace {

// nanoflann result set for "the nearest point, but only within a radius": starting with the radius as the worst
// distance lets the tree skip every branch farther away, which is most of them at the fine ICP stages.
class NearestWithinResultSet {
 public:
  explicit NearestWithinResultSet(double max_squared_distance) : worst_(max_squared_distance) {}
  std::size_t size() const { return found_ ? 1 : 0; }
  bool full() const { return true; }
  bool addPoint(double squared_distance, std::uint32_t index) {
    if (squared_distance < worst_) {
      worst_ = squared_distance;
      index_ = index;
      found_ = true;
    }
    return true;
  }
  double worstDist() const { return worst_; }
  bool found() const { return found_; }
  std::uint32_t index() const { return index_; }

 private:
  double worst_;
  std::uint32_t index_ = 0;
  bool found_ = false;
};

}  // namespace

PointKdTree::PointKdTree(const std::vector<Eigen::Vector3d>& points, std::size_t leaf_size)
    : adaptor_{points},
      tree_(std::make_unique<Tree>(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size))) {}

bool PointKdTree::Nearest(const Eigen::Vector3d& query, double max_distance_m, std::uint32_t& index,
                          double& distance_m) const {
  if (adaptor_.points.empty()) return false;
  NearestWithinResultSet result(max_distance_m * max_distance_m);
  tree_->findNeighbors(result, query.data(), nanoflann::SearchParams());
  if (!result.found()) return false;
  index = result.index();
  distance_m = std::sqrt(result.worstDist());
  return true;
}

std::size_t PointKdTree::KNearest(const Eigen::Vector3d& query, std::size_t k, std::uint32_t* indices,
                                  double* squared_distances) const {
  if (adaptor_.points.empty()) return 0;
  return tree_->knnSearch(query.data(), k, indices, squared_distances);
}

}  // namespace vantage
