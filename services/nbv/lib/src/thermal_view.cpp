#include "vantage/nbv/thermal_view.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "vantage/geometry/angles.hpp"
#include "vantage/nbv/voxel_traversal.hpp"

namespace vantage::nbv {
namespace {

struct ShotAxes {
  Eigen::Vector3d forward, right, up;
};

ShotAxes AxesOf(const ThermalCameraSettings& camera, std::uint32_t shot) {
  const double pan = 2.0 * std::numbers::pi * shot / camera.shots, tilt = Radians(camera.tilt_deg);
  ShotAxes axes;
  axes.forward = {std::cos(tilt) * std::cos(pan), std::cos(tilt) * std::sin(pan), std::sin(tilt)};
  axes.right = {std::sin(pan), -std::cos(pan), 0.0};
  axes.up = axes.right.cross(axes.forward);
  return axes;
}

// The face a ray entering voxel `index` from voxel `previous` meets: the side facing `previous`.
int EntrySide(const VoxelGrid& grid, std::size_t previous, std::size_t index) {
  const long step = static_cast<long>(index) - static_cast<long>(previous);
  const long plane = static_cast<long>(grid.size.x()) * grid.size.y();
  const int axis = std::labs(step) == 1 ? 0 : std::labs(step) == plane ? 2 : 1;
  return 2 * axis + (step > 0 ? 1 : 0);
}

// Calls `sensed(voxel, side)` for the structural (or explored-edge) face a ray meets first, if it meets one.
template <typename Sensed>
void TraceThermalRay(const VoxelGrid& grid, const StructuralSurface& surface, const Eigen::Vector3d& origin,
                     const Eigen::Vector3f& direction, double max_range_m, Sensed&& sensed) {
  std::size_t previous = grid.states.size();
  TraverseRay(grid, origin, direction, max_range_m, [&](std::size_t index, double) {
    const VoxelState state = grid.states[index];
    const int side = previous < grid.states.size() ? EntrySide(grid, previous, index) : -1;
    // Free space and unknown space away from the explored edge let the ray on; a surface or that edge ends it.
    if (state == VoxelState::kFree || (state == VoxelState::kUnknown && (side < 0 || !surface.Has(index, side)))) {
      previous = index;
      return true;
    }
    if (side >= 0 && surface.Has(index, side)) sensed(index, side);
    return false;
  });
}

}  // namespace

ThermalCameraSettings ThermalCameraSettingsOf(const NbvSettings& settings) {
  return {settings.thermal_shots,    settings.thermal_horizontal_fov_deg, settings.thermal_vertical_fov_deg,
          settings.thermal_tilt_deg, settings.thermal_max_range_m,        settings.thermal_ray_spacing_range_m};
}

std::vector<Eigen::Vector3f> ThermalRayDirections(const ThermalCameraSettings& camera, double resolution_m) {
  const double step = resolution_m / camera.ray_spacing_range_m;
  const double half_h = Radians(camera.horizontal_fov_deg) / 2, half_v = Radians(camera.vertical_fov_deg) / 2;
  const int columns = std::max(1, static_cast<int>(std::ceil(2 * half_h / step)));
  const int rows = std::max(1, static_cast<int>(std::ceil(2 * half_v / step)));
  std::vector<Eigen::Vector3f> directions;
  directions.reserve(static_cast<std::size_t>(camera.shots) * columns * rows);
  for (std::uint32_t shot = 0; shot < camera.shots; ++shot) {
    const ShotAxes axes = AxesOf(camera, shot);
    // Bin centres, so neighbouring shots' edge rays do not repeat each other.
    for (int row = 0; row < rows; ++row) {
      const double up = std::tan(-half_v + (row + 0.5) * 2 * half_v / rows);
      for (int column = 0; column < columns; ++column) {
        const double right = std::tan(-half_h + (column + 0.5) * 2 * half_h / columns);
        directions.push_back((axes.forward + right * axes.right + up * axes.up).normalized().cast<float>());
      }
    }
  }
  return directions;
}

bool InThermalView(const ThermalCameraSettings& camera, const Eigen::Vector3d& direction) {
  const double tan_h = std::tan(Radians(camera.horizontal_fov_deg) / 2);
  const double tan_v = std::tan(Radians(camera.vertical_fov_deg) / 2);
  for (std::uint32_t shot = 0; shot < camera.shots; ++shot) {
    const ShotAxes axes = AxesOf(camera, shot);
    const double depth = direction.dot(axes.forward);
    if (depth <= 0.0) continue;
    if (std::abs(direction.dot(axes.right)) <= tan_h * depth && std::abs(direction.dot(axes.up)) <= tan_v * depth)
      return true;
  }
  return false;
}

std::vector<std::uint8_t> SensedStructuralFaces(const VoxelGrid& grid, const StructuralSurface& surface,
                                                const std::vector<Eigen::Vector3d>& origins,
                                                const ThermalCameraSettings& camera) {
  std::vector<std::uint8_t> sensed(grid.states.size(), 0);
  const std::vector<Eigen::Vector3f> directions = ThermalRayDirections(camera, grid.resolution_m);
  const std::size_t ray_count = directions.size();
  // Setting a bit is idempotent, so any order of (origin, ray) pairs gives the same result.
  tbb::parallel_for(std::size_t{0}, origins.size() * ray_count, [&](std::size_t n) {
    TraceThermalRay(grid, surface, origins[n / ray_count], directions[n % ray_count], camera.max_range_m,
                    [&](std::size_t voxel, int side) {
                      std::atomic_ref<std::uint8_t>(sensed[voxel])
                          .fetch_or(static_cast<std::uint8_t>(1u << side), std::memory_order_relaxed);
                    });
  });
  return sensed;
}

std::vector<std::uint32_t> NewlySensedFaces(const VoxelGrid& grid, const StructuralSurface& surface,
                                            const std::vector<std::uint8_t>& sensed,
                                            const std::vector<Eigen::Vector3d>& origins,
                                            const ThermalCameraSettings& camera) {
  const std::vector<Eigen::Vector3f> directions = ThermalRayDirections(camera, grid.resolution_m);
  // One stamp per face and view, so a face many rays meet counts once without clearing a set per view.
  struct Scratch {
    std::vector<std::uint32_t> stamps;
    std::uint32_t current = 0;
  };
  tbb::enumerable_thread_specific<Scratch> scratches;
  std::vector<std::uint32_t> gains(origins.size(), 0);
  tbb::parallel_for(std::size_t{0}, origins.size(), [&](std::size_t i) {
    Scratch& scratch = scratches.local();
    if (scratch.stamps.size() != 6 * grid.states.size()) scratch.stamps.assign(6 * grid.states.size(), 0);
    const std::uint32_t stamp = ++scratch.current;
    if (!grid.Contains(grid.VoxelAt(origins[i]))) return;
    std::uint32_t gain = 0;
    for (const Eigen::Vector3f& direction : directions) {
      TraceThermalRay(grid, surface, origins[i], direction, camera.max_range_m, [&](std::size_t voxel, int side) {
        if ((sensed[voxel] >> side & 1u) != 0) return;
        std::uint32_t& seen = scratch.stamps[6 * voxel + static_cast<std::size_t>(side)];
        if (seen == stamp) return;
        seen = stamp;
        ++gain;
      });
    }
    gains[i] = gain;
  });
  return gains;
}

}  // namespace vantage::nbv
