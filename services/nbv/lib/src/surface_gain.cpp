#include "vantage/nbv/surface_gain.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "vantage/geometry/angles.hpp"
#include "vantage/nbv/voxel_traversal.hpp"

namespace vantage::nbv {
namespace {

Eigen::Vector3i CoordOf(const VoxelGrid& grid, std::size_t index) {
  const std::size_t sx = static_cast<std::size_t>(grid.size.x());
  const std::size_t sy = static_cast<std::size_t>(grid.size.y());
  return {static_cast<int>(index % sx), static_cast<int>((index / sx) % sy), static_cast<int>(index / (sx * sy))};
}

// The 26 neighbour offsets of a voxel and their unit directions, in a fixed order (bit i of a neighbour mask).
struct NeighbourOffsets {
  Eigen::Vector3i offset[26];
  Eigen::Vector3d unit[26];
  NeighbourOffsets() {
    int i = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          offset[i] = Eigen::Vector3i(dx, dy, dz);
          unit[i] = offset[i].cast<double>().normalized();
          ++i;
        }
  }
};
const NeighbourOffsets kNeighbours;

// Which of a voxel's 26 neighbours are free: what its surface normal is estimated from, whoever looks at it.
std::uint32_t FreeNeighbours(const VoxelGrid& grid, const Eigen::Vector3i& voxel) {
  std::uint32_t mask = 0;
  for (int i = 0; i < 26; ++i) {
    const Eigen::Vector3i next = voxel + kNeighbours.offset[i];
    if (grid.Contains(next) && grid.At(next) == VoxelState::kFree) mask |= 1u << i;
  }
  return mask;
}

// The outward normal of the surface in an occupied voxel, as seen from `towards_viewer`: the mean offset of the
// free neighbours on the viewer's side (a wall voxel has free space in front of it). Falls back to facing the viewer.
Eigen::Vector3d FaceNormal(std::uint32_t free_neighbours, const Eigen::Vector3d& towards_viewer) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 26; ++i) {
    if ((free_neighbours >> i & 1u) != 0 && kNeighbours.unit[i].dot(towards_viewer) > 0.0) sum += kNeighbours.unit[i];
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
  return settings.ray_step_deg > 0.0 ? Radians(settings.ray_step_deg) : resolution_m / settings.ray_spacing_range_m;
}

// A scan's nearest occupied voxel per direction (equirectangular azimuth x elevation bins), each voxel splatted over
// the bins its cube covers as seen from the origin, so nothing behind it shows through between bins.
struct RangeImage {
  double bin_rad = 0.0;
  int width = 0;
  int height = 0;
  std::vector<float> nearest;
  std::vector<double> row_cos;  // per row, the cosine of its edge nearest the horizon (azimuth widens by its inverse)
  int Row(double elevation) const {
    return std::clamp(static_cast<int>((elevation + std::numbers::pi / 2) / bin_rad), 0, height - 1);
  }
  int Column(double azimuth) const {
    const int column = static_cast<int>(std::floor((azimuth + std::numbers::pi) / bin_rad)) % width;
    return column < 0 ? column + width : column;
  }
  float At(double azimuth, double elevation) const {
    return nearest[static_cast<std::size_t>(Row(elevation)) * width + Column(azimuth)];
  }
};

// Bins are as wide as a voxel seen from this far: finer than any voxel nearer, so near occluders keep their shape.
constexpr double kRangeImageReachM = 16.0;

void BuildRangeImage(const VoxelGrid& grid, const std::vector<std::size_t>& occupied, const Eigen::Vector3d& origin,
                     double max_range_m, double bin_rad, RangeImage& image) {
  image.bin_rad = bin_rad;
  image.width = static_cast<int>(std::ceil(2.0 * std::numbers::pi / bin_rad));
  image.height = static_cast<int>(std::ceil(std::numbers::pi / bin_rad));
  image.nearest.assign(static_cast<std::size_t>(image.width) * image.height, std::numeric_limits<float>::infinity());
  image.row_cos.resize(static_cast<std::size_t>(image.height));
  for (int row = 0; row < image.height; ++row) {
    const double row_low = -std::numbers::pi / 2 + row * bin_rad;
    image.row_cos[static_cast<std::size_t>(row)] = std::max(std::cos(row_low), std::cos(row_low + bin_rad));
  }
  const double half = 0.5 * grid.resolution_m;
  // A voxel occludes up to the range of any voxel it may hide: beyond max range + a voxel no target lies.
  const double reach = max_range_m + grid.resolution_m;
  for (std::size_t index : occupied) {
    const Eigen::Vector3d offset = grid.CentreOf(CoordOf(grid, index)) - origin;
    const double range = offset.norm();
    if (range <= half || range > reach) continue;
    const double elevation = std::asin(std::clamp(offset.z() / range, -1.0, 1.0));
    const double azimuth = std::atan2(offset.y(), offset.x());
    // The cube's half extent as an angle, at least most of a bin so neighbouring far voxels leave no gap.
    const double radius = std::max(std::atan(half / range), 0.75 * bin_rad);
    const float value = static_cast<float>(range);
    const int row_first = image.Row(elevation - radius), row_last = image.Row(elevation + radius);
    for (int row = row_first; row <= row_last; ++row) {
      const double cos_elevation = image.row_cos[static_cast<std::size_t>(row)];
      float* line = image.nearest.data() + static_cast<std::size_t>(row) * image.width;
      const double azimuth_half = radius / std::max(cos_elevation, 1e-6);
      if (azimuth_half >= std::numbers::pi) {
        for (int column = 0; column < image.width; ++column) line[column] = std::min(line[column], value);
        continue;
      }
      const int column_first = static_cast<int>(std::floor((azimuth - azimuth_half + std::numbers::pi) / bin_rad));
      const int column_last = static_cast<int>(std::floor((azimuth + azimuth_half + std::numbers::pi) / bin_rad));
      for (int column = column_first; column <= column_last; ++column) {
        const int wrapped = ((column % image.width) + image.width) % image.width;
        line[wrapped] = std::min(line[wrapped], value);
      }
    }
  }
}

}  // namespace

double SamplingQuality(double range_m, double incidence_cos, const SurfaceGainSettings& settings) {
  if (incidence_cos < settings.min_incidence_cos || range_m > settings.rays.max_range_m) return 0.0;
  const double spacing = std::max(range_m, 1e-3) * Radians(settings.scan_step_deg);
  const double radius = settings.coverage_distance_m;
  return std::min(1.0, std::numbers::pi * radius * radius * incidence_cos / (spacing * spacing));
}

SurfaceField EstimateSurfaceField(const VoxelGrid& grid, const std::vector<ScanViewpoint>& scans,
                                  const SurfaceGainSettings& settings) {
  auto started = std::chrono::steady_clock::now();
  SurfaceField field;
  field.captured.assign(6 * grid.states.size(), 0.0f);
  std::vector<std::size_t> occupied;
  for (std::size_t i = 0; i < grid.states.size(); ++i)
    if (grid.states[i] == VoxelState::kOccupied) occupied.push_back(i);
  // Whether an occupied voxel was in a scan's line of sight: the scan's nearest occupied voxel in that direction is
  // this one or a neighbour of it (a ray to the centre of a wall voxel may clip the wall's next voxel first). A range
  // image per scan answers it with one look-up per (voxel, scan) pair; tracing every pair's ray cost seconds at
  // 0.1 m. Scans are applied in order, a few images at a time, so the field does not depend on the thread count.
  const double bin_rad = grid.resolution_m / kRangeImageReachM;
  const double neighbour_m = std::sqrt(3.0) * grid.resolution_m;
  constexpr std::size_t kScansAtOnce = 8;
  std::vector<RangeImage> images(std::min(kScansAtOnce, scans.size()));
  for (std::size_t first = 0; first < scans.size(); first += kScansAtOnce) {
    const std::size_t count = std::min(kScansAtOnce, scans.size() - first);
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
      const ScanViewpoint& scan = scans[first + i];
      BuildRangeImage(grid, occupied, scan.origin, std::min(scan.max_range_m, settings.rays.max_range_m), bin_rad,
                      images[i]);
    });
    tbb::parallel_for(std::size_t{0}, occupied.size(), [&](std::size_t n) {
      const std::size_t index = occupied[n];
      const Eigen::Vector3i voxel = CoordOf(grid, index);
      const Eigen::Vector3d centre = grid.CentreOf(voxel);
      const std::uint32_t free_neighbours = FreeNeighbours(grid, voxel);
      for (std::size_t i = 0; i < count; ++i) {
        const ScanViewpoint& scan = scans[first + i];
        const Eigen::Vector3d offset = centre - scan.origin;
        const double range = offset.norm();
        if (range < settings.rays.min_range_m || range > std::min(scan.max_range_m, settings.rays.max_range_m))
          continue;
        const Eigen::Vector3d direction = offset / range;
        const double elevation = std::asin(std::clamp(direction.z(), -1.0, 1.0));
        if (elevation < Radians(scan.min_elevation_deg) || elevation > Radians(scan.max_elevation_deg)) continue;
        if (images[i].At(std::atan2(direction.y(), direction.x()), elevation) < range - neighbour_m) continue;
        const Eigen::Vector3d normal = FaceNormal(free_neighbours, -direction);
        const double quality = SamplingQuality(range, normal.dot(-direction), settings);
        float& captured = field.captured[6 * index + static_cast<std::size_t>(SideOf(normal))];
        captured = static_cast<float>(1.0 - (1.0 - captured) * (1.0 - quality));
      }
    });
  }

  field.captured_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  started = std::chrono::steady_clock::now();
  field.stale.assign(grid.states.size(), 0);
  GainSettings all_round = settings.rays;
  // Candidates look no lower than the phase's field of view from the scanner height every scan was taken at: when
  // that is above the horizon (MEP), the unknown voxels they meet beyond min range lie above that height, where no
  // scan's downward ray reaches.
  all_round.fov_min_deg = settings.rays.fov_min_deg > 0.0 ? 0.0 : -90.0;
  all_round.fov_max_deg = 90.0;
  // Stale voxels are the ones rays meet: as dense as a room's far wall needs, whatever the phase's candidate rays.
  all_round.ray_spacing_range_m = std::max(all_round.ray_spacing_range_m, 8.0);
  const std::vector<Eigen::Vector3f> directions = RayDirections(all_round, grid.resolution_m);
  // Every (scan, ray) pair in parallel: rays of different scans meet the same voxels, and marking one stale is an
  // idempotent store, so an atomic byte keeps it race-free and the result independent of the order.
  const std::size_t ray_count = directions.size();
  tbb::parallel_for(std::size_t{0}, scans.size() * ray_count, [&](std::size_t n) {
    const ScanViewpoint& scan = scans[n / ray_count];
    const Eigen::Vector3f& direction = directions[n % ray_count];
    const double low = std::sin(Radians(scan.min_elevation_deg));
    const double high = std::sin(Radians(scan.max_elevation_deg));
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
  field.stale_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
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
  const double interior_pass = std::exp(-grid.resolution_m / settings.unknown_free_path_m);
  for (const Eigen::Vector3f& direction_f : directions) {
    const Eigen::Vector3d direction = direction_f.cast<double>();
    bool ended = false;
    double reach = 1.0;  // chance the ray gets this far through unknown voxels
    double last_range_m = 0.0;
    VoxelState last_state = VoxelState::kFree;
    bool stopped = false;
    TraverseRay(grid, origin, direction_f, settings.rays.max_range_m, [&](std::size_t index, double range_m) {
      const VoxelState state = grid.states[index];
      last_state = state;
      last_range_m = range_m;
      if (state == VoxelState::kFree) return true;
      if (state == VoxelState::kOccupied) {
        stopped = true;
        if (range_m < min_range) return false;
        if (!ended) ++view.base.rays_on_map;
        if (scratch.stamps[index] != stamp) {
          scratch.stamps[index] = stamp;
          const Eigen::Vector3i voxel = CoordOf(grid, index);
          const Eigen::Vector3d normal = FaceNormal(FreeNeighbours(grid, voxel), -direction);
          const double incidence = normal.dot(-direction);
          const double quality = SamplingQuality(range_m, incidence, settings);
          const double missing = 1.0 - field.At(index, SideOf(normal));
          view.surface_gain += reach * quality * missing * HitWeight(face_m2 * incidence, range_m, ray_step);
        }
        return false;
      }
      // Unknown: a frontier of known surface, stale (seen in clear sight and still unresolved: inside a solid) or
      // open space.
      const bool frontier = field.stale[index] != 0 || NextToOccupied(grid, CoordOf(grid, index));
      if (range_m >= min_range) {
        if (!ended) ++view.base.rays_into_unknown;
        ended = true;
        if (scratch.stamps[index] != stamp) {
          scratch.stamps[index] = stamp;
          ++view.base.gain;
          const double weight = field.stale[index] ? 0.0 : frontier ? 1.0 : 1.0 - interior_pass;
          view.unknown_gain += reach * weight * SamplingQuality(range_m, settings.unknown_assumed_cos, settings) *
                               HitWeight(face_m2, range_m, ray_step);
        }
      }
      reach *= frontier ? settings.unknown_transmittance : interior_pass;
      return true;
    });
    // A ray that leaves the region of interest still in unknown space meets the building's envelope there (the region
    // is bounded by the sensed walls, floor and ceiling) if nothing before: the surface its solid angle covers at that
    // range, in faces, for what of the ray got this far.
    const bool left_region = !stopped && last_state == VoxelState::kUnknown &&
                             last_range_m + grid.resolution_m < settings.rays.max_range_m && last_range_m >= min_range;
    if (left_region) {
      const double footprint = last_range_m * ray_step;
      view.unknown_gain += reach * SamplingQuality(last_range_m, settings.unknown_assumed_cos, settings) * footprint *
                           footprint / face_m2;
    }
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
