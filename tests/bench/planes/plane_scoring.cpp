#include "plane_scoring.hpp"

#include <cstdio>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/thermal_model/plane_labels.hpp"

namespace vantage::bench {
namespace {

// The ground truth asks whether a scan point lies within 2 cm of a surface sample: a 1 cm thinning of the combined
// cloud answers the same and keeps its neighbour search small.
constexpr double kThinningVoxelM = 0.01;

void PrintPlane(const eval::PlaneIndexes& indexes, const std::vector<eval::GroundTruthPlane>& truth,
                const std::vector<thermal_model::Plane>& planes) {
  const Eigen::Vector3d& centre = truth[indexes.ground_truth_id].visible_centroid;
  std::printf(
      "    GT %3u %-7s at (%6.2f, %6.2f, %5.2f) %6.1f m2 %s pieces %zu cover %5.1f %% matched %3d (%s) dc %6.1f mm dv "
      "%6.1f mm a %5.2f deg "
      "boundary %6.0f mm\n",
      indexes.ground_truth_id, std::string(thermal_model::LabelName(indexes.label)).c_str(), centre.x(), centre.y(),
      centre.z(), indexes.visible_area_m2, indexes.found ? "found  " : "MISSING", indexes.pieces,
      100.0 * indexes.coverage_share, indexes.matched,
      indexes.matched >= 0
          ? std::string(thermal_model::LabelName(planes[static_cast<std::size_t>(indexes.matched)].label)).c_str()
          : "-",
      1000.0 * indexes.centre_distance_m, 1000.0 * indexes.vertex_distance_m, indexes.angle_deg,
      1000.0 * indexes.boundary_error_m);
  if (indexes.matched < 0) return;
  // The largest piece's extent: a piece reaching past the visible part, or short of it, shows here.
  const thermal_model::Plane& piece = planes[static_cast<std::size_t>(indexes.matched)];
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& vertex : piece.vertices) box.extend(vertex);
  Eigen::AlignedBox3d seen;
  for (const Eigen::Vector3d& sample : truth[indexes.ground_truth_id].visible_samples) seen.extend(sample);
  if (box.isEmpty() || seen.isEmpty()) return;
  std::printf(
      "           largest piece %u: %.1f m2, %zu vertexes, %zu holes, x %.2f..%.2f y %.2f..%.2f z %.2f..%.2f; "
      "visible x %.2f..%.2f y %.2f..%.2f z %.2f..%.2f\n",
      piece.id, piece.area_m2, piece.vertices.size(), piece.holes.size(), box.min().x(), box.max().x(), box.min().y(),
      box.max().y(), box.min().z(), box.max().z(), seen.min().x(), seen.max().x(), seen.min().y(), seen.max().y(),
      seen.min().z(), seen.max().z());
}

}  // namespace

PlaneTruth MakePlaneTruth(const sim::World& world, const std::vector<Eigen::Vector3f>& combined, double min_area_m2) {
  PointCloud cloud;
  cloud.points.reserve(combined.size());
  for (const Eigen::Vector3f& point : combined) cloud.points.push_back(point.cast<double>());
  const PointCloud thinned = VoxelDownsample(cloud, kThinningVoxelM);
  cloud = {};
  PlaneTruth truth;
  truth.planes = eval::GroundTruthPlanes(world.mesh, thinned.points);
  truth.scoring.min_visible_area_m2 = min_area_m2;
  return truth;
}

eval::PlaneMapScore ScoreInto(const PlaneTruth& truth, const std::vector<thermal_model::Plane>& planes, MethodRow& row,
                              bool detail) {
  const eval::PlaneMapScore score = eval::ScorePlanes(truth.planes, planes, truth.scoring);
  row.planes = planes.size();
  row.structural_found = score.found;
  row.structural_total = score.judged;
  row.over_segmented = score.over_segmented;
  std::vector<double> dc, dv, angle, boundary;
  for (const eval::PlaneIndexes& indexes : score.planes) {
    if (!indexes.found) continue;
    dc.push_back(indexes.centre_distance_m);
    dv.push_back(indexes.vertex_distance_m);
    angle.push_back(indexes.angle_deg);
    boundary.push_back(indexes.boundary_error_m);
  }
  row.dc_m = SpreadOf(dc);
  row.dv_m = SpreadOf(dv);
  row.angle_deg = SpreadOf(angle);
  row.boundary_m = SpreadOf(boundary);
  row.labelled_area_share = score.labelled_area_share;
  row.visible_structural_area_m2 = score.visible_structural_area_m2;
  row.false_structural = score.false_structural;
  row.false_structural_on_other_surface = score.false_structural_on_other_surface;
  row.false_other = score.false_other;
  if (detail) {
    std::printf("  %s, %s: %zu planes; judged ground-truth planes:\n", row.world.c_str(), row.method.c_str(),
                planes.size());
    for (const eval::PlaneIndexes& indexes : score.planes) PrintPlane(indexes, truth.planes, planes);
    for (const int index : score.false_plane_indexes) {
      const thermal_model::Plane& plane = planes[static_cast<std::size_t>(index)];
      std::printf("    false %-7s plane %u: %.2f m2, centroid (%.2f, %.2f, %.2f), normal (%.2f, %.2f, %.2f)\n",
                  std::string(thermal_model::LabelName(plane.label)).c_str(), plane.id, plane.area_m2,
                  plane.centroid.x(), plane.centroid.y(), plane.centroid.z(), plane.normal.x(), plane.normal.y(),
                  plane.normal.z());
    }
  }
  return score;
}

std::vector<thermal_model::Plane> LabelBaseline(std::vector<thermal_model::Plane> planes) {
  thermal_model::LabelPlanes(planes);
  return planes;
}

}  // namespace vantage::bench
