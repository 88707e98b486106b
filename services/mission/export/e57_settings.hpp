#pragma once

#include <string>

#include "mission/export/mission_frame_crs.hpp"

namespace vantage::mission {

// The namespace of Vantage's E57 extension (the per-point `vantage:temperature`, kelvin), declared in e57Root as the
// standard asks of extensions.
inline constexpr const char* kVantageE57Namespace = "urn:vantage:e57:1.0";

struct E57Settings {
  std::string file_guid = "vantage-export";  // the mission's id, say; each scan's guid is "<file_guid>/scan/<index>"
  std::string coordinate_metadata = kMissionFrameWkt;
  double creation_gps_time_s = 0.0;  // GPS seconds, 0 when unknown
  // A data packet's largest size, 64 to 65536 bytes (the standard's limit, and the default): smaller packets mean
  // finer seeking through the index.
  int max_data_packet_bytes = 65536;
};

}  // namespace vantage::mission
