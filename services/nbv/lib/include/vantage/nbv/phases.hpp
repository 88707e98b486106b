#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/occupancy_map.hpp"
#include "vantage/nbv/plan_next_view.hpp"

namespace vantage::nbv {

// BIMBot 4.2: structural scanning first; when it stops, the MEP phase (finer map, upward field of view, and the
// scanner set the same way); when that stops too, the mission is complete.
enum class Phase : std::uint8_t { kStructural, kMep };

struct PhaseSettings {
  double resolution_m = 0.4;
  double fov_min_deg = -60.0;
  double fov_max_deg = 90.0;
  // Upward rays see the same ceiling from neighbouring cells: a coarser candidate sub-grid in the MEP phase keeps a
  // 0.1 m step within seconds, and the refinement around the best candidates restores the fine placement.
  double candidate_spacing_m = 0.4;
  std::uint32_t stop_unknown_voxels = 20;
  double stop_surface_fraction = 0.005;
  double explore_unknown_m2 = 0.0;  // see NbvSettings: structural rooms behind doors; MEP looks up, not into rooms
  // Gain rays lie a voxel apart at this range: the far wall of a room (structural); the ceiling, which the MEP
  // phase's upward rays meet within a few metres, so a finer map does not need 16 times the rays.
  double ray_spacing_range_m = 8.0;
  // See NbvSettings. The MEP phase's share is of the whole building: its upward views each see a small patch.
  double stop_window_m = 0.0;
};

struct PhasedSettings {
  NbvSettings common;  // strategy, robot, scanner and decay; the phase fields of it are overwritten per phase
  PhaseSettings structural{.resolution_m = 0.4,
                           .fov_min_deg = -60.0,
                           .fov_max_deg = 90.0,
                           .candidate_spacing_m = 0.4,
                           .stop_unknown_voxels = 20,
                           .stop_surface_fraction = 0.015,
                           .explore_unknown_m2 = 8.0,
                           .ray_spacing_range_m = 8.0,
                           .stop_window_m = 10.0};
  PhaseSettings mep{.resolution_m = 0.1,
                    .fov_min_deg = 30.0,
                    .fov_max_deg = 90.0,
                    .candidate_spacing_m = 0.8,
                    .stop_unknown_voxels = 20,
                    .stop_surface_fraction = 0.002,
                    .explore_unknown_m2 = 0.0,
                    .ray_spacing_range_m = 4.0,
                    .stop_window_m = 0.0};
  bool mep_phase = true;  // false: the mission completes when the structural phase stops
  // Keep the MEP map up to date during the structural phase, so the switch is immediate (costs insertion time).
  bool prepare_mep_map = true;

  // Empty when every field of both phases (as SettingsFor gives them) is within its range; else the first that is not.
  std::optional<std::string> Validate() const;
};

NbvSettings SettingsFor(const PhasedSettings& settings, Phase phase);

struct PhasedPlan {
  NbvPlan plan;
  Phase phase = Phase::kStructural;  // the phase the plan was made in: the robot scans next with its field of view
  bool phase_advanced = false;       // the structural phase stopped and this plan is the MEP phase's first
  bool mission_complete = false;     // the last phase stopped
};

// Plans in `phase`; when the structural phase stops (for any reason but the scan cap), rebuilds the map at the MEP
// resolution and plans the MEP phase's first view in the same call.
PhasedPlan PlanPhased(OccupancyMap& map, const PlanarPose& robot_pose, Phase phase, const PhasedSettings& settings);

}  // namespace vantage::nbv
