#pragma once

#include <vector>

#include "mission_thermal.hpp"
#include "vantage/thermal_model/anomalies.hpp"
#include "vantage/thermal_model/doors.hpp"
#include "vantage/thermal_model/orthoimage.hpp"
#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/thermal_voxel_model.hpp"
#include "vantage/v1/thermal_model.pb.h"

namespace vantage::thermal_model {

struct ThermalResultSettings {
  ThermalVoxelSettings voxels;
  AnomalySettings anomalies;
  OrthoimageSettings orthoimages;
  DoorSettings doors;
  double cloud_voxel_m = 0.05;  // the thermal cloud's default downsampling (a wall of 10 m² keeps 4000 points)
  double min_cloud_voxel_m = 0.005;
};

// The thermal results of a mission from its planes and its scans' temperatures (MoPATD 58.4): the voxel model on the
// structural planes, its anomalies, one orthoimage per sensed structural plane, the doors of the walls and the 3D
// thermal cloud (the points' temperatures averaged by weight per cloud voxel). Without temperatures only the doors
// and the structural area come.
v1::ThermalResults BuildThermalResults(const std::vector<Plane>& planes, const MissionThermal& thermal,
                                       const v1::GetThermalRequest& request, const ThermalResultSettings& settings);

// The cloud alone: each scan's points binned in `voxel_m` cubes, a cube's position and temperature the
// weighted means of its points'.
v1::ThermalCloud DownsampledThermalCloud(const std::vector<ThermalPoints>& scans, double voxel_m);

}  // namespace vantage::thermal_model
