#pragma once

#include <string>

#include "vantage/v1/thermal_model.pb.h"

namespace vantage {

// The files a mission's thermal results are delivered as (the thermal-model service's ThermalResults, mission
// frame): what `vantage-eval` writes into runs/<id>/ and the REST API answers.
//
// thermal.ply (GET /v1/missions/{id}/thermal): binary little-endian PLY, one vertex per point that has a temperature,
// float x y z (m) and float `temperature` (°C).
std::string ThermalPly(const v1::ThermalCloud& cloud, const std::string& comment = "");
// Writes ThermalPly to `path`; throws std::runtime_error naming the path when it cannot.
void WriteThermalPly(const std::string& path, const v1::ThermalCloud& cloud, const std::string& comment = "");

// anomalies.json (GET /v1/missions/{id}/anomalies): [{"plane_id", "kind": "cold"|"warm", "centre": [x,y,z],
// "area_m2", "delta_k", "confidence", "outline": [[x,y,z], ...]}], in the service's order (per plane, the largest
// |ΔT|·area first).
std::string AnomaliesJson(const v1::ThermalResults& results);

// doors.json (GET /v1/missions/{id}/doors): {"doors": [{"plane_id", "centre": [x,y,z], "width_m", "height_m",
// "rooms": [a, b]}], "sensed_structural_share", "structural_area_m2", "sensed_structural_area_m2"}; a room of -1 is
// none.
std::string DoorsJson(const v1::ThermalResults& results);

// The orthoimage of a plane, or null.
const v1::Orthoimage* FindOrthoimage(const v1::ThermalResults& results, std::uint32_t plane_id);

}  // namespace vantage
