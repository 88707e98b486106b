#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "eval/sampled_surface.hpp"
#include "eval/thermal_score.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/v1/fleet.grpc.pb.h"

namespace vantage::eval {

// vantage-eval's thermal part: the mission's thermal results (Fleet.GetThermal) written as runs/<id>/thermal.ply,
// anomalies.json, doors.json and orthoimages/<plane_id>.png, and scored against the simulator (temperature error
// median / p95, the share of the visible structural area with a temperature, the planted anomalies found). Returns the
// figures for summary.json's "thermal" key (null when the mission has no temperatures), or throws
// std::runtime_error when the fleet service fails.
nlohmann::json EvaluateThermal(v1::Fleet::Stub& fleet, const std::string& token, const std::string& mission_id,
                               double timeout_s, const sim::World& world, const SampledSurface& surface,
                               const std::vector<std::uint8_t>& visible, const Eigen::Isometry3d& world_from_mission,
                               const std::vector<AnomalyPoint>& planted, const std::filesystem::path& out_dir);

}  // namespace vantage::eval
