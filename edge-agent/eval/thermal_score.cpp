#include "eval/thermal_score.hpp"

#include <algorithm>
#include <cmath>

#include "vantage/geometry/kdtree.hpp"

namespace vantage::eval {
namespace {

bool IsStructural(sim::SurfaceClass surface_class) {
  return surface_class == sim::SurfaceClass::kWall || surface_class == sim::SurfaceClass::kFloor ||
         surface_class == sim::SurfaceClass::kCeiling;
}

double Quantile(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  const std::size_t index = std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

}  // namespace

ThermalScore ScoreThermal(const sim::World& world, const SampledSurface& surface,
                          const std::vector<std::uint8_t>& visible, const std::vector<Eigen::Vector3d>& points_world,
                          const std::vector<float>& temperature_c, const ThermalScoreSettings& settings) {
  ThermalScore score;
  score.points = points_world.size();
  std::vector<Eigen::Vector3d> sample_points;
  sample_points.reserve(surface.samples.size());
  for (const sim::SurfaceSample& sample : surface.samples) sample_points.push_back(sample.point);
  if (!sample_points.empty() && !points_world.empty()) {
    const PointKdTree samples(sample_points);
    std::vector<double> errors;
    double signed_sum = 0.0;
    for (std::size_t i = 0; i < points_world.size(); ++i) {
      std::uint32_t nearest = 0;
      double distance_m = 0.0;
      if (!samples.Nearest(points_world[i], settings.max_truth_distance_m, nearest, distance_m)) continue;
      const double truth_c =
          world.thermal.TemperatureK(world.mesh, surface.triangles[nearest], points_world[i]) - 273.15;
      const double error = static_cast<double>(temperature_c[i]) - truth_c;
      errors.push_back(std::abs(error));
      signed_sum += error;
    }
    score.judged = errors.size();
    if (!errors.empty()) {
      score.mean_signed_error_k = signed_sum / static_cast<double>(errors.size());
      score.max_error_k = *std::max_element(errors.begin(), errors.end());
      score.median_error_k = Quantile(errors, 0.5);
      score.p95_error_k = Quantile(errors, 0.95);
    }
  }
  const bool any_points = !points_world.empty();
  // The tree keeps a reference to its points, so both are named vectors that outlive it (a temporary built in the
  // argument died at the end of the statement and the queries read freed memory: vantage-eval crashed on two_rooms).
  const std::vector<Eigen::Vector3d> placeholder = {Eigen::Vector3d::Zero()};
  const PointKdTree thermal(any_points ? points_world : placeholder);
  for (std::size_t i = 0; i < surface.samples.size(); ++i) {
    const sim::SurfaceSample& sample = surface.samples[i];
    if (!IsStructural(sample.surface_class) || (!visible.empty() && visible[i] == 0)) continue;
    score.visible_structural_area_m2 += sample.area_m2;
    std::uint32_t nearest = 0;
    double distance_m = 0.0;
    if (any_points && thermal.Nearest(sample.point, settings.sensed_distance_m, nearest, distance_m)) {
      score.sensed_visible_structural_area_m2 += sample.area_m2;
    }
  }
  if (score.visible_structural_area_m2 > 0) {
    score.sensed_share = score.sensed_visible_structural_area_m2 / score.visible_structural_area_m2;
  }
  return score;
}

AnomalyScore MatchAnomalies(const std::vector<AnomalyPoint>& planted, const std::vector<AnomalyPoint>& reported,
                            double max_distance_m) {
  AnomalyScore score;
  std::vector<bool> claimed(reported.size(), false);
  for (const AnomalyPoint& truth : planted) {
    AnomalyMatch match;
    std::size_t best = reported.size();
    for (std::size_t r = 0; r < reported.size(); ++r) {
      if ((reported[r].delta_k < 0) != (truth.delta_k < 0)) continue;
      const double distance_m = (reported[r].centre - truth.centre).norm();
      if (distance_m <= max_distance_m && (best == reported.size() || distance_m < match.centre_distance_m)) {
        best = r;
        match.centre_distance_m = distance_m;
      }
    }
    if (best < reported.size()) {
      match.found = true;
      match.delta_k_error = reported[best].delta_k - truth.delta_k;
      claimed[best] = true;
      ++score.found;
    }
    score.planted.push_back(match);
  }
  score.false_reports = static_cast<std::size_t>(std::count(claimed.begin(), claimed.end(), false));
  return score;
}

}  // namespace vantage::eval
