#pragma once

#include <vector>

#include "vantage/rpc/flags.hpp"
#include "vantage/thermal_model/plane_map_settings.hpp"

namespace vantage::thermal_model {

// One flag per PlaneMapSettings field (`--voxel-size-m`, `--min-region-voxels`, ...), each defaulting to the
// struct's own default, so the service has no defaults of its own.
std::vector<FlagSpec> PlaneMapFlagSpecs();
// The settings the flags give (unchecked: the caller runs PlaneMapSettings::Validate).
PlaneMapSettings PlaneMapSettingsFrom(const Flags& flags);

}  // namespace vantage::thermal_model
