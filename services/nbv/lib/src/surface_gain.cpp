#include "vantage/nbv/surface_gain.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "vantage/nbv/voxel_traversal.hpp"

namespace vantage::nbv {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Eigen::Vector3i CoordOf(const VoxelGrid& grid, std::size_t index) {
  const std::size_t sx = static_cast<std::size_t>(grid.size.x());
  const std::size_t sy = static_cast<std::size_t>(grid.size.y());
  return {static_cast<int>(index % sx), static_cast<int>((index / sx) % sy), static_cast<int>(index / (sx * sy))};
}

// The outward normal of the surface in an occupied voxel, as seen from `towards_viewer`: the mean offset of the
// free neighbours on the viewer's side (a wall voxel has free space in front of it). Falls back to facing the viewer.
Eigen::Vector3d FaceNormal(const VoxelGrid& grid, const Eigen::Vector3i& voxel, const Eigen::Vector3d& towards_viewer) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector3i offset(dx, dy, dz);
        const Eigen::Vector3i next = voxel + offset;
        if (offset.dot(offset) == 0 || !grid.Contains(next) || grid.At(next) != VoxelState::kFree) continue;
        const Eigen::Vector3d unit = offset.cast<double>().normalized();
        if (unit.dot(towards_viewer) > 0.0) sum += unit;
      }
    }
  }
  const double norm = sum.norm();
  return norm > 1e-9 ? Eigen::Vector3d(sum / norm) : towards_viewer;
}

int SideOf(const Eigen::Vector3d& normal) {
  int axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  return 2 * axis + (normal[axis] < 0.0 ? 1 : 0);
}

bool NextToOccupied(const VoxelGrid& grid, const Eigen::Vector3i& voxel) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      Eigen::Vector3i next = voxel;
      next[axis] += sign;
      if (grid.Contains(next) && grid.At(next) == VoxelState::kOccupied) return true;
    }
  }
  return false;
}

// Rays are spaced `ray_step_rad` apart, so a face of projected area a at range r is hit with probability about
// a / (r * step)^2 when that is below 1; weighting each hit by the inverse keeps far surfaces from being undercounted.
double HitWeight(double projected_area_m2, double range_m, double ray_step_rad) {
  const double spread = range_m * ray_step_rad;
  const double expected_hits = projected_area_m2 / (spread * spread);
  return expected_hits >= 1.0 ? 1.0 : 1.0 / std::max(expected_hits, 1e-3);
}

double RayStepRad(const GainSettings& settings, double resolution_m) {
  return settings.ray_step_deg > 0.0 ? settings.ray_step_deg * kDegToRad : resolution_m / 8.0;
}

}  // namespace

double SamplingQuality(double range_m, double incidence_cos, const SurfaceGainSettings& settings) {
  if (incidence_cos < settings.min_incidence_cos || range_m > settings.rays.max_range_m) return 0.0;
  const double spacing = std::max(range_m, 1e-3) * settings.scan_step_deg * kDegToRad;
  const double radius = settings.coverage_distance_m;
  return std::min(1.0, std::numbers::pi * radius * radius * incidence_cos / (spacing * spacing));
}

SurfaceField EstimateSurfaceField(const VoxelGrid& grid, const std::vector<ScanViewpoint>& scans,
                                  const SurfaceGainSettings& settings) {
  SurfaceField field;
  field.captured.assign(6 * grid.states.size(), 0.0f);
  std::vector<std::size_t> occupied;
  for (std::size_t i = 0; i < grid.states.size(); ++i)
    if (grid.states[i] == VoxelState::kOccupied) occupied.push_back(i);
  // Each occupied voxel looks back at every scan origin: seen when the ray from the origin towards it first meets
  // this voxel or a neighbour of it (a ray to the centre of a wall voxel may clip the wall's next voxel first).
  tbb::parallel_for(std::size_t{0}, occupied.size(), [&](std::size_t n) {
    const std::size_t index = occupied[n];
    const Eigen::Vector3i voxel = CoordOf(grid, index);
    const Eigen::Vector3d centre = grid.CentreOf(voxel);
    for (const ScanViewpoint& scan : scans) {
      const Eigen::Vector3d& origin = scan.origin;
      const Eigen::Vector3d offset = centre - origin;
      const double range = offset.norm();
      if (range < settings.rays.min_range_m || range > std::min(scan.max_range_m, settings.rays.max_range_m)) continue;
      const Eigen::Vector3d direction = offset / range;
      const double elevation_deg = std::asin(std::clamp(direction.z(), -1.0, 1.0)) / kDegToRad;
      if (elevation_deg < scan.min_elevation_deg || elevation_deg > scan.max_elevation_deg) continue;
      bool seen = false;
      TraverseRay(grid, origin, direction.cast<float>(), range + grid.resolution_m, [&](std::size_t at, double) {
        if (grid.states[at] != VoxelState::kOccupied) return true;
        seen = at == index || ((CoordOf(grid, at) - voxel).cwiseAbs().maxCoeff() <= 1);
        return false;
      });
      if (!seen) continue;
      const Eigen::Vector3d normal = FaceNormal(grid, voxel, -direction);
      const double quality = SamplingQuality(range, normal.dot(-direction), settings);
      float& captured = field.captured[6 * index + static_cast<std::size_t>(SideOf(normal))];
      captured = static_cast<float>(1.0 - (1.0 - captured) * (1.0 - quality));
    }
  });

  field.stale.assign(grid.states.size(), 0);
  GainSettings all_round = settings.rays;
  all_round.fov_min_deg = -90.0;
  all_round.fov_max_deg = 90.0;
  const std::vector<Eigen::Vector3f> directions = RayDirections(all_round, grid.resolution_m);
  // Every (scan, ray) pair in parallel: rays of different scans meet the same voxels, and marking one stale is an
  // idempotent store, so an atomic byte keeps it race-free and the result independent of the order.
  const std::size_t ray_count = directions.size();
  tbb::parallel_for(std::size_t{0}, scans.size() * ray_count, [&](std::size_t n) {
    const ScanViewpoint& scan = scans[n / ray_count];
    const Eigen::Vector3f& direction = directions[n % ray_count];
    const double low = std::sin(scan.min_elevation_deg * kDegToRad);
    const double high = std::sin(scan.max_elevation_deg * kDegToRad);
    if (direction.z() < low || direction.z() > high) return;
    const double max_range = std::min(scan.max_range_m, settings.rays.max_range_m);
    TraverseRay(grid, scan.origin, direction, max_range, [&](std::size_t index, double range_m) {
      const VoxelState state = grid.states[index];
      if (state == VoxelState::kFree) return true;
      if (state == VoxelState::kUnknown && range_m >= settings.rays.min_range_m)
        std::atomic_ref<std::uint8_t>(field.stale[index]).store(1, std::memory_order_relaxed);
      return false;
    });
  });
  return field;
}

SurfaceView EstimateSurfaceView(const VoxelGrid& grid, const SurfaceField& field, const Eigen::Vector3d& origin,
                                const std::vector<Eigen::Vector3f>& directions, const SurfaceGainSettings& settings,
                                GainScratch& scratch) {
  SurfaceView view;
  if (!grid.Contains(grid.VoxelAt(origin))) return view;
  const std::uint32_t stamp = NextStamp(grid, scratch);
  const double ray_step = RayStepRad(settings.rays, grid.resolution_m);
  const double face_m2 = grid.resolution_m * grid.resolution_m;
  const double min_range = settings.rays.min_range_m;
  for (const Eigen::Vector3f& direction_f : directions) {
    const Eigen::Vector3d direction = direction_f.cast<double>();
    bool ended = false;
    double reach = 1.0;  // chance the ray gets this far through unknown voxels
    TraverseRay(grid, origin, direction_f, settings.rays.max_range_m, [&](std::size_t index, double range_m) {
      const VoxelState state = grid.states[index];
      if (state == VoxelState::kFree) return true;
      if (state == VoxelState::kOccupied) {
        if (range_m < min_range) return false;
        if (!ended) ++view.base.rays_on_map;
        if (scratch.stamps[index] != stamp) {
          scratch.stamps[index] = stamp;
          const Eigen::Vector3i voxel = CoordOf(grid, index);
          const Eigen::Vector3d normal = FaceNormal(grid, voxel, -direction);
          const double incidence = normal.dot(-direction);
          const double quality = SamplingQuality(range_m, incidence, settings);
          const double missing = 1.0 - field.At(index, SideOf(normal));
          view.surface_gain += reach * quality * missing * HitWeight(face_m2 * incidence, range_m, ray_step);
        }
        return false;
      }
      // Unknown.
      if (range_m >= min_range) {
        if (!ended) ++view.base.rays_into_unknown;
        ended = true;
        if (scratch.stamps[index] != stamp) {
          scratch.stamps[index] = stamp;
          ++view.base.gain;
          const double weight = field.stale[index]                           ? 0.0
                                : NextToOccupied(grid, CoordOf(grid, index)) ? 1.0
                                                                             : settings.unknown_interior_weight;
          view.unknown_gain += reach * weight * SamplingQuality(range_m, settings.unknown_assumed_cos, settings) *
                               HitWeight(face_m2, range_m, ray_step);
        }
      }
      reach *= settings.unknown_transmittance;
      return true;
    });
  }
  return view;
}

std::vector<SurfaceView> EstimateSurfaceViewsParallel(const VoxelGrid& grid, const SurfaceField& field,
                                                      const std::vector<Eigen::Vector3d>& origins,
                                                      const SurfaceGainSettings& settings) {
  const std::vector<Eigen::Vector3f> directions = RayDirections(settings.rays, grid.resolution_m);
  tbb::enumerable_thread_specific<GainScratch> scratches;
  std::vector<SurfaceView> views(origins.size());
  tbb::parallel_for(std::size_t{0}, origins.size(), [&](std::size_t i) {
    views[i] = EstimateSurfaceView(grid, field, origins[i], directions, settings, scratches.local());
  });
  return views;
}

}  // namespace vantage::nbv
