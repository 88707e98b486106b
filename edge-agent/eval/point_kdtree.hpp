#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <nanoflann.hpp>

namespace vantage::eval {

// nanoflann's view of a point list (it must outlive the tree), for the evaluator's nearest-neighbour queries.
struct PointListAdaptor {
  const std::vector<Eigen::Vector3d>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t index, std::size_t dimension) const { return points[index][dimension]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using PointKdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointListAdaptor>,
                                                        PointListAdaptor, 3, std::size_t>;

}  // namespace vantage::eval
