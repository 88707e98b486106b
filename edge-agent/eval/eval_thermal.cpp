#include "eval/eval_thermal.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>

#include <grpcpp/grpcpp.h>

#include "vantage/auth/grpc_auth.hpp"
#include "vantage/wire/thermal_files.hpp"

namespace vantage::eval {
namespace {

void WriteBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

Eigen::Vector3d Xyz(const v1::Vector3& vector) { return {vector.x(), vector.y(), vector.z()}; }

}  // namespace

nlohmann::json EvaluateThermal(v1::Fleet::Stub& fleet, const std::string& token, const std::string& mission_id,
                               double timeout_s, const sim::World& world, const SampledSurface& surface,
                               const std::vector<std::uint8_t>& visible, const Eigen::Isometry3d& world_from_mission,
                               const std::vector<AnomalyPoint>& planted, const std::filesystem::path& out_dir) {
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::milliseconds(static_cast<long>(timeout_s * 1000)));
  v1::GetMissionRequest request;
  request.set_mission_id(mission_id);
  v1::ThermalResults results;
  const grpc::Status status = fleet.GetThermal(&context, request, &results);
  if (!status.ok()) throw std::runtime_error("GetThermal failed: " + status.error_message());

  // A mission without temperatures (no camera, or no calibration) leaves the run folder as it always was.
  if (results.cloud().temperature_c_size() == 0) {
    std::printf("thermal: no temperatures (no shots, or the robot has no calibration)\n");
    return nullptr;
  }
  std::filesystem::create_directories(out_dir / "orthoimages");
  WriteThermalPly((out_dir / "thermal.ply").string(), results.cloud(),
                  "vantage thermal cloud, mission frame, temperature in degC");
  WriteBytes(out_dir / "anomalies.json", AnomaliesJson(results) + "\n");
  WriteBytes(out_dir / "doors.json", DoorsJson(results) + "\n");
  for (const v1::Orthoimage& image : results.orthoimages()) {
    WriteBytes(out_dir / "orthoimages" / (std::to_string(image.plane_id()) + ".png"), image.png());
  }

  const v1::ThermalCloud& cloud = results.cloud();
  std::vector<Eigen::Vector3d> points_world;
  std::vector<float> temperature_c(cloud.temperature_c().begin(), cloud.temperature_c().end());
  points_world.reserve(temperature_c.size());
  for (std::size_t i = 0; i < temperature_c.size(); ++i) {
    const Eigen::Vector3d mission(cloud.xyz_m(static_cast<int>(3 * i)), cloud.xyz_m(static_cast<int>(3 * i + 1)),
                                  cloud.xyz_m(static_cast<int>(3 * i + 2)));
    points_world.push_back(world_from_mission * mission);
  }
  const ThermalScore score = ScoreThermal(world, surface, visible, points_world, temperature_c);
  std::vector<AnomalyPoint> reported;
  for (const v1::ThermalAnomaly& anomaly : results.anomalies()) {
    reported.push_back({world_from_mission * Xyz(anomaly.centre()), anomaly.delta_k()});
  }
  const AnomalyScore anomalies = MatchAnomalies(planted, reported);
  std::printf(
      "thermal: %zu points (%zu judged), error median %.3f K, p95 %.3f K, max %.3f K, bias %+.3f K; sensed %.1f %% of "
      "%.1f m2 visible structural area (service: %.1f %%); anomalies %d reported, %zu of %zu planted found, %zu false; "
      "%d orthoimages, %d doors\n",
      score.points, score.judged, score.median_error_k, score.p95_error_k, score.max_error_k, score.mean_signed_error_k,
      100.0 * score.sensed_share, score.visible_structural_area_m2, 100.0 * results.sensed_structural_share(),
      results.anomalies_size(), anomalies.found, planted.size(), anomalies.false_reports, results.orthoimages_size(),
      results.doors_size());
  nlohmann::json planted_rows = nlohmann::json::array();
  for (std::size_t i = 0; i < planted.size(); ++i) {
    const AnomalyMatch& match = anomalies.planted[i];
    planted_rows.push_back({{"centre", {planted[i].centre.x(), planted[i].centre.y(), planted[i].centre.z()}},
                            {"delta_k", planted[i].delta_k},
                            {"found", match.found},
                            {"centre_distance_m", match.centre_distance_m},
                            {"delta_k_error", match.delta_k_error}});
  }
  return {{"points", score.points},
          {"judged_points", score.judged},
          {"error_median_k", score.median_error_k},
          {"error_p95_k", score.p95_error_k},
          {"error_max_k", score.max_error_k},
          {"error_mean_signed_k", score.mean_signed_error_k},
          {"visible_structural_area_m2", score.visible_structural_area_m2},
          {"sensed_visible_structural_share", score.sensed_share},
          {"service_sensed_structural_share", results.sensed_structural_share()},
          {"anomalies_reported", results.anomalies_size()},
          {"planted_anomalies_found", anomalies.found},
          {"false_anomalies", anomalies.false_reports},
          {"planted", std::move(planted_rows)},
          {"orthoimages", results.orthoimages_size()},
          {"doors", results.doors_size()}};
}

}  // namespace vantage::eval
