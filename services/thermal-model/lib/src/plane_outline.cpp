#include "vantage/thermal_model/plane_outline.hpp"

#include <algorithm>
#include <cmath>

#include "vantage/thermal_model/concave_hull.hpp"
#include "vantage/thermal_model/douglas_peucker.hpp"
#include "vantage/thermal_model/plane_projection.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {
namespace {

std::vector<Eigen::Vector3d> Lift(const std::vector<Eigen::Vector2d>& ring, const PlaneFrame& frame) {
  std::vector<Eigen::Vector3d> lifted;
  lifted.reserve(ring.size());
  for (const Eigen::Vector2d& uv : ring) lifted.push_back(LiftFromPlane(uv, frame));
  return lifted;
}

}  // namespace

std::vector<Plane> OutlinePlanes(const VoxelMap& map, const std::vector<const PlaneRegion*>& group,
                                 const PlaneMapSettings& settings) {
  std::vector<std::uint64_t> inliers;
  for (const PlaneRegion* region : group) inliers.insert(inliers.end(), region->inliers.begin(), region->inliers.end());
  std::sort(inliers.begin(), inliers.end());
  inliers.erase(std::unique(inliers.begin(), inliers.end()), inliers.end());
  const std::optional<PlaneFit> fit = FitPlane(map, inliers);
  if (!fit) return {};

  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const PlaneRegion* region : group) {
    for (const Eigen::Vector3d& p : region->support_centroids) {
      if (std::abs(fit->normal.dot(p) - fit->offset_m) <= settings.ransac_distance_m) {
        points.push_back(p);
        mean += p;
      }
    }
  }
  if (points.size() < 3) return {};
  mean /= static_cast<double>(points.size());
  const PlaneFrame frame = FrameOnPlane(fit->normal, fit->offset_m, mean);
  const std::vector<Eigen::Vector2d> projected = ProjectOntoPlane(points, frame);

  ConcaveHullSettings hull;
  hull.cell_m = settings.hull_cell_m;
  hull.closing_gap_m = settings.closing_gap_m;
  hull.min_area_m2 = settings.min_plane_area_m2;
  const std::vector<Polygon2> polygons = ConcaveHull(projected, hull);

  std::vector<Plane> planes;
  for (const Polygon2& raw : polygons) {
    const Polygon2 polygon = SimplifyPolygon(raw, settings.simplify_tolerance_m);
    const double area_m2 = Area(polygon);
    if (polygon.outline.size() < 3 || area_m2 < settings.min_plane_area_m2) continue;
    Plane plane;
    plane.normal = fit->normal;
    plane.offset_m = fit->offset_m;
    plane.centroid = LiftFromPlane(AreaCentroid(polygon), frame);
    plane.vertices = Lift(polygon.outline, frame);
    for (const auto& hole : polygon.holes) plane.holes.push_back(Lift(hole, frame));
    plane.triangles = Triangulate(polygon);
    plane.area_m2 = area_m2;
    plane.points = fit->points;
    plane.rmse_m = fit->rmse_m;
    planes.push_back(std::move(plane));
  }
  // A group whose projection falls apart into several patches shares its points between them by area.
  if (planes.size() > 1) {
    double total_area = 0.0;
    for (const Plane& plane : planes) total_area += plane.area_m2;
    for (Plane& plane : planes) {
      plane.points =
          static_cast<std::uint64_t>(std::llround(static_cast<double>(fit->points) * plane.area_m2 / total_area));
    }
  }
  return planes;
}

}  // namespace vantage::thermal_model
