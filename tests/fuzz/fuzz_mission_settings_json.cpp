// A REST CreateMission body as the gateway reads it: the REST words to enum names, proto JSON into the request,
// then the defaults and the checks CreateMission applies.
#include <google/protobuf/util/json_util.h>

#include <stdexcept>
#include <string>

#include "mission/lib/mission_settings.hpp"
#include "vantage/v1/fleet.pb.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string body(reinterpret_cast<const char*>(data), size);
  std::string named;
  try {
    named = vantage::mission::EnumNamesFromRestWords(body);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  vantage::v1::CreateMissionRequest request;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  if (!google::protobuf::util::JsonStringToMessage(named, &request, options).ok()) return 0;
  const vantage::mission::MissionDefaults defaults;
  const vantage::v1::MissionSettings settings = vantage::mission::WithDefaults(request.settings(), defaults);
  if (!vantage::mission::Validate(settings, defaults)) {
    for (const auto phase : {vantage::v1::PHASE_STRUCTURAL, vantage::v1::PHASE_MEP}) {
      vantage::mission::ScannerSettingsFor(settings, phase, defaults);
      vantage::mission::PlannerSettingsFor(settings, phase, defaults);
    }
  }
  return 0;
}
