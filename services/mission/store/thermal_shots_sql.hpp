#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <pqxx/pqxx>

#include "vantage/v1/scan.pb.h"

// The thermal shots' SQL that StoreScan shares with thermal_shots.cpp; internal to the store.
namespace vantage::mission::sql {

// Inserts shots of a scan whose row exists (re-sent indexes are ignored); store::Invalid for an index at or past
// `shot_count`, before anything is written.
void InsertThermalShots(pqxx::work& tx, const std::string& scan_id, std::uint32_t shot_count,
                        const std::map<std::uint32_t, v1::ThermalShot>& shots);
std::uint32_t CountThermalShotsIn(pqxx::work& tx, const std::string& scan_id);

}  // namespace vantage::mission::sql
