#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/gain.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/structural_surface.hpp"
#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

// The thermal camera of MoPATD's 360° thermal scan: `shots` pinhole images at pans 0, 360/shots, ... deg from the
// mission frame's x axis, each tilted up by tilt_deg. The planner does not know the robot's heading at the next scan,
// and shots that tile 360 deg see the same whatever it is, but for the corners of their images.
struct ThermalCameraSettings {
  std::uint32_t shots = 8;
  double horizontal_fov_deg = 45.0;
  double vertical_fov_deg = 37.0;
  double tilt_deg = 0.0;
  double max_range_m = 100.0;
  double ray_spacing_range_m = 24.0;  // rays a voxel apart at this range
};
ThermalCameraSettings ThermalCameraSettingsOf(const NbvSettings& settings);

// Unit ray directions filling every shot's image, about resolution / ray_spacing_range_m rad apart.
std::vector<Eigen::Vector3f> ThermalRayDirections(const ThermalCameraSettings& camera, double resolution_m);
// Whether a direction from the camera centre lies in one of the shots' images (for checks against the rays).
bool InThermalView(const ThermalCameraSettings& camera, const Eigen::Vector3d& direction);

// Per voxel, the bits of its structural faces a thermal scan from any of `origins` has sensed: the face of the first
// occupied voxel a ray meets, within max range, through free (and unknown) space.
std::vector<std::uint8_t> SensedStructuralFaces(const VoxelGrid& grid, const StructuralSurface& surface,
                                                const std::vector<Eigen::Vector3d>& origins,
                                                const ThermalCameraSettings& camera);

// The structural faces a thermal scan from each origin would sense that no scan has sensed yet (distinct faces, by
// the same rays). In parallel over the origins.
std::vector<std::uint32_t> NewlySensedFaces(const VoxelGrid& grid, const StructuralSurface& surface,
                                            const std::vector<std::uint8_t>& sensed,
                                            const std::vector<Eigen::Vector3d>& origins,
                                            const ThermalCameraSettings& camera);

}  // namespace vantage::nbv
