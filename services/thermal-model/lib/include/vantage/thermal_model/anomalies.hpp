#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/thermal_voxel_model.hpp"

namespace vantage::thermal_model {

struct AnomalySettings {
  double sigma_factor = 3.5;           // k: a cell deviates when |ΔT| > max(k·σ, min_delta_k), σ = 1.4826·MAD
  double min_delta_k = 1.0;            // the smallest deviation worth reporting, whatever the noise
  double min_area_m2 = 0.02;           // smaller regions are noise or a stray reflection
  std::uint32_t min_cells = 6;         // and so are regions of fewer voxels
  bool linear_baseline = true;         // a robust tilted baseline (a wall's vertical gradient); false: the median alone
  std::uint32_t min_plane_cells = 50;  // planes with fewer sensed voxels have no trustworthy baseline

  std::optional<std::string> Validate() const;
};

enum class AnomalyKind : std::uint8_t { kCold, kWarm };
std::string_view AnomalyKindName(AnomalyKind kind);  // "cold", "warm" (anomalies.json)

// A cold or warm region of a structural plane against that plane's robust baseline.
struct Anomaly {
  std::uint32_t plane_id = 0;
  AnomalyKind kind = AnomalyKind::kCold;
  Eigen::Vector3d centre_mission = Eigen::Vector3d::Zero();  // the region's area centroid on the plane
  double area_m2 = 0.0;
  double delta_k = 0.0;  // the median deviation of the region's voxels from the baseline (negative: cold)
  double noise_k = 0.0;  // the plane's σ, the yardstick of delta_k
  std::uint32_t cells = 0;
  std::vector<Eigen::Vector3d> outline_mission;  // the region's convex outline on the plane, counter-clockwise
  double confidence = 0.0;                       // 0..1, from ΔT over the noise and the region's size
};

// The plane's baseline temperature at (u, v): offset + gradient·(u, v).
struct ThermalBaseline {
  double offset_c = 0.0;
  Eigen::Vector2d gradient_k_per_m = Eigen::Vector2d::Zero();
  double sigma_k = 0.0;  // 1.4826·MAD of the residuals
  double At(const Eigen::Vector2d& uv) const { return offset_c + gradient_k_per_m.dot(uv); }
};
// nullopt when the plane has fewer than min_plane_cells sensed voxels.
std::optional<ThermalBaseline> FitBaseline(const PlaneThermalMap& map, const AnomalySettings& settings);

// The anomalies of one plane, largest |ΔT|·area first.
std::vector<Anomaly> FindPlaneAnomalies(const PlaneThermalMap& map, const AnomalySettings& settings);
// Every structural plane's anomalies, plane by plane in the maps' order.
std::vector<Anomaly> FindAnomalies(const std::vector<PlaneThermalMap>& maps, const AnomalySettings& settings);

}  // namespace vantage::thermal_model
