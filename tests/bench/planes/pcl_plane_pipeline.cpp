#include "pcl_plane_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/project_inliers.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/concave_hull.h>

#include "vantage/thermal_model/plane_projection.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::bench {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

Eigen::Vector3d ToEigen(const pcl::PointXYZ& point) { return point.getVector3fMap().cast<double>(); }

// ConcaveHull returns every boundary ring of the patch unordered: the larger rings are outlines, a ring inside one
// is a hole of it. Outlines are turned counter-clockwise, holes clockwise (Polygon2's convention).
std::vector<thermal_model::Polygon2> NestRings(std::vector<std::vector<Eigen::Vector2d>> rings) {
  std::sort(rings.begin(), rings.end(), [](const auto& a, const auto& b) {
    return std::abs(thermal_model::SignedArea(a)) > std::abs(thermal_model::SignedArea(b));
  });
  std::vector<thermal_model::Polygon2> polygons;
  for (std::vector<Eigen::Vector2d>& ring : rings) {
    if (ring.size() < 3) continue;
    const bool counter_clockwise = thermal_model::SignedArea(ring) > 0.0;
    thermal_model::Polygon2* outer = nullptr;
    for (thermal_model::Polygon2& polygon : polygons)
      if (thermal_model::Contains(thermal_model::Polygon2{polygon.outline, {}}, ring.front())) outer = &polygon;
    if (outer == nullptr) {
      if (!counter_clockwise) std::reverse(ring.begin(), ring.end());
      polygons.push_back({std::move(ring), {}});
    } else {
      if (counter_clockwise) std::reverse(ring.begin(), ring.end());
      outer->holes.push_back(std::move(ring));
    }
  }
  return polygons;
}

Eigen::Vector3d NearestOrigin(const std::vector<Eigen::Vector3d>& origins, const Eigen::Vector3d& point) {
  Eigen::Vector3d nearest = point + Eigen::Vector3d::UnitZ();
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& origin : origins) {
    const double distance = (origin - point).squaredNorm();
    if (distance < best) {
      best = distance;
      nearest = origin;
    }
  }
  return nearest;
}

// RANSAC (refit by least squares on its inliers), projection, concave hull: the planes of one region.
void PlanesOfRegion(const Cloud::Ptr& cloud, const pcl::PointIndices::Ptr& region,
                    const std::vector<Eigen::Vector3d>& origins, const PclPipelineSettings& settings,
                    std::vector<thermal_model::Plane>& planes) {
  pcl::SACSegmentation<pcl::PointXYZ> ransac;
  ransac.setOptimizeCoefficients(true);
  ransac.setModelType(pcl::SACMODEL_PLANE);
  ransac.setMethodType(pcl::SAC_RANSAC);
  ransac.setDistanceThreshold(settings.ransac_distance_m);
  ransac.setMaxIterations(settings.ransac_iterations);
  ransac.setInputCloud(cloud);
  ransac.setIndices(region);
  auto inliers = pcl::make_shared<pcl::PointIndices>();
  auto coefficients = pcl::make_shared<pcl::ModelCoefficients>();
  ransac.segment(*inliers, *coefficients);
  if (inliers->indices.size() < static_cast<std::size_t>(settings.min_region_points)) return;

  Eigen::Vector3d normal(coefficients->values[0], coefficients->values[1], coefficients->values[2]);
  const double scale = normal.norm();
  normal /= scale;
  double offset_m = -coefficients->values[3] / scale;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const int index : inliers->indices) mean += ToEigen((*cloud)[static_cast<std::size_t>(index)]);
  mean /= static_cast<double>(inliers->indices.size());
  if (normal.dot(NearestOrigin(origins, mean) - mean) < 0.0) {
    normal = -normal;
    offset_m = -offset_m;
  }
  double squared_sum = 0.0;
  for (const int index : inliers->indices) {
    const double distance = normal.dot(ToEigen((*cloud)[static_cast<std::size_t>(index)])) - offset_m;
    squared_sum += distance * distance;
  }
  const double rmse_m = std::sqrt(squared_sum / static_cast<double>(inliers->indices.size()));

  pcl::ProjectInliers<pcl::PointXYZ> projection;
  projection.setModelType(pcl::SACMODEL_PLANE);
  projection.setInputCloud(cloud);
  projection.setIndices(inliers);
  projection.setModelCoefficients(coefficients);
  auto projected = pcl::make_shared<Cloud>();
  projection.filter(*projected);

  pcl::ConcaveHull<pcl::PointXYZ> hull;
  hull.setAlpha(settings.hull_alpha_m);
  hull.setDimension(2);
  hull.setInputCloud(projected);
  Cloud hull_points;
  std::vector<pcl::Vertices> hull_rings;
  hull.reconstruct(hull_points, hull_rings);

  const thermal_model::PlaneFrame frame = thermal_model::FrameOnPlane(normal, offset_m, mean);
  std::vector<std::vector<Eigen::Vector2d>> rings;
  for (const pcl::Vertices& hull_ring : hull_rings) {
    std::vector<Eigen::Vector3d> ring;
    for (const std::uint32_t index : hull_ring.vertices) ring.push_back(ToEigen(hull_points[index]));
    rings.push_back(thermal_model::ProjectOntoPlane(ring, frame));
  }
  for (const thermal_model::Polygon2& polygon : NestRings(std::move(rings))) {
    const double area_m2 = thermal_model::Area(polygon);
    if (area_m2 < settings.min_plane_area_m2) continue;
    thermal_model::Plane plane;
    plane.normal = normal;
    plane.offset_m = offset_m;
    plane.centroid = thermal_model::LiftFromPlane(thermal_model::AreaCentroid(polygon), frame);
    for (const Eigen::Vector2d& uv : polygon.outline) plane.vertices.push_back(thermal_model::LiftFromPlane(uv, frame));
    for (const std::vector<Eigen::Vector2d>& hole : polygon.holes) {
      plane.holes.emplace_back();
      for (const Eigen::Vector2d& uv : hole) plane.holes.back().push_back(thermal_model::LiftFromPlane(uv, frame));
    }
    plane.triangles = thermal_model::Triangulate(polygon);
    plane.area_m2 = area_m2;
    plane.points = inliers->indices.size();
    plane.rmse_m = rmse_m;
    plane.id = static_cast<std::uint32_t>(planes.size() + 1);
    planes.push_back(std::move(plane));
  }
}

}  // namespace

PclPipelineSettings PclSettingsFrom(const thermal_model::PlaneMapSettings& settings) {
  PclPipelineSettings pcl_settings;
  pcl_settings.voxel_size_m = settings.voxel_size_m;
  pcl_settings.outlier_neighbours = settings.outlier_neighbours;
  pcl_settings.outlier_stddev = settings.outlier_stddev;
  pcl_settings.normal_radius_m = settings.normal_radius_m;
  pcl_settings.smoothness_angle_deg = settings.smoothness_angle_deg;
  pcl_settings.max_curvature = settings.max_curvature;
  pcl_settings.min_region_points = settings.min_region_voxels;
  pcl_settings.ransac_distance_m = settings.ransac_distance_m;
  pcl_settings.ransac_iterations = settings.ransac_iterations;
  // A Delaunay triangle across a gap of width g has a circumradius of at least g / 2: gaps narrower than the
  // closing gap are kept closed, as the plane map's hull closes them.
  pcl_settings.hull_alpha_m = std::max(settings.closing_gap_m / 2.0, 1.5 * settings.voxel_size_m);
  pcl_settings.min_plane_area_m2 = settings.min_plane_area_m2;
  return pcl_settings;
}

PclPipelineResult RunPclPlanePipeline(const std::vector<Eigen::Vector3f>& mission_points,
                                      const std::vector<Eigen::Vector3d>& scanner_origins,
                                      const PclPipelineSettings& settings) {
  PclPipelineResult result;
  const Clock::time_point start = Clock::now();
  auto raw = pcl::make_shared<Cloud>();
  raw->reserve(mission_points.size());
  for (const Eigen::Vector3f& point : mission_points) raw->push_back(pcl::PointXYZ(point.x(), point.y(), point.z()));

  Clock::time_point step = Clock::now();
  auto voxels = pcl::make_shared<Cloud>();
  pcl::VoxelGrid<pcl::PointXYZ> voxel_grid;
  const auto leaf_m = static_cast<float>(settings.voxel_size_m);
  voxel_grid.setLeafSize(leaf_m, leaf_m, leaf_m);
  voxel_grid.setInputCloud(raw);
  voxel_grid.filter(*voxels);
  raw.reset();
  result.timings.voxel_s = SecondsSince(step);

  step = Clock::now();
  auto cloud = pcl::make_shared<Cloud>();
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> outliers;
  outliers.setMeanK(settings.outlier_neighbours);
  outliers.setStddevMulThresh(settings.outlier_stddev);
  outliers.setInputCloud(voxels);
  outliers.filter(*cloud);
  result.voxels = cloud->size();
  result.timings.outliers_s = SecondsSince(step);

  step = Clock::now();
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> normal_estimation;
  normal_estimation.setInputCloud(cloud);
  normal_estimation.setSearchMethod(tree);
  normal_estimation.setRadiusSearch(settings.normal_radius_m);
  normal_estimation.compute(*normals);
  result.timings.normals_s = SecondsSince(step);

  step = Clock::now();
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> region_growing;
  region_growing.setMinClusterSize(settings.min_region_points);
  region_growing.setMaxClusterSize(std::numeric_limits<int>::max());
  region_growing.setSearchMethod(tree);
  region_growing.setNumberOfNeighbours(static_cast<unsigned int>(settings.region_neighbours));
  region_growing.setInputCloud(cloud);
  region_growing.setInputNormals(normals);
  region_growing.setSmoothnessThreshold(static_cast<float>(settings.smoothness_angle_deg * M_PI / 180.0));
  region_growing.setCurvatureThreshold(static_cast<float>(settings.max_curvature));
  std::vector<pcl::PointIndices> regions;
  region_growing.extract(regions);
  result.regions = regions.size();
  result.timings.regions_s = SecondsSince(step);

  step = Clock::now();
  for (pcl::PointIndices& region : regions)
    PlanesOfRegion(cloud, pcl::make_shared<pcl::PointIndices>(std::move(region)), scanner_origins, settings,
                   result.planes);
  result.timings.polygons_s = SecondsSince(step);
  result.timings.total_s = SecondsSince(start);
  return result;
}

}  // namespace vantage::bench
