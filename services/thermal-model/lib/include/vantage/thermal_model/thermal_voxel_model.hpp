#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"

namespace vantage::thermal_model {

// One scan's temperatures (the thermal cloud's output): mission-frame points, each with a temperature in °C and a
// fusion weight (> 0; from viewing angle and distance). The three vectors have one entry per point.
struct ThermalPoints {
  std::vector<Eigen::Vector3d> points_mission;
  std::vector<float> temperature_c;
  std::vector<float> weight;
};

// The thermal voxel model's parameters (MoPATD 58.4).
struct ThermalVoxelSettings {
  double cell_m = 0.05;                // a voxel's edge along the plane
  double max_plane_distance_m = 0.05;  // a voxel's half-thickness across it: farther points are not the surface's
  std::uint32_t min_points = 1;        // a voxel with fewer points has no temperature (is not sensed)

  std::optional<std::string> Validate() const;
};

// One voxel of a plane: the weighted mean of the temperatures of the points inside it, their weighted standard
// deviation and how many there were (across every scan).
struct ThermalCell {
  float mean_c = 0.0f;
  float spread_k = 0.0f;
  float weight = 0.0f;
  std::uint32_t count = 0;
};

// A plane's voxels as a raster in its own frame (FrameOnPlane at the plane's centroid; walls upright: v up). Cell
// (column, row) covers min_uv + cell_m·[column, column + 1) × [row, row + 1); `inside` marks the cells whose centre
// lies in the plane's polygon, the only ones that can hold a temperature. Row-major, row 0 at the lowest v.
struct PlaneThermalMap {
  std::uint32_t plane_id = 0;
  PlaneLabel label = PlaneLabel::kOther;
  PlaneFrame frame;
  Polygon2 polygon;  // the plane's outline and holes in the frame
  Eigen::Vector2d min_uv = Eigen::Vector2d::Zero();
  double cell_m = 0.05;
  int columns = 0;
  int rows = 0;
  std::vector<std::uint8_t> inside;
  std::vector<ThermalCell> cells;
  std::uint32_t min_points = 1;  // from the settings: a cell holds a temperature when count >= min_points

  std::size_t Index(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(column);
  }
  bool Sensed(std::size_t index) const { return inside[index] != 0 && cells[index].count >= min_points; }
  Eigen::Vector2d CellCentreUv(int column, int row) const {
    return min_uv + cell_m * Eigen::Vector2d(column + 0.5, row + 0.5);
  }
  Eigen::Vector3d CellCentreMission(int column, int row) const;
  double AreaM2() const;        // the inside cells' area
  double SensedAreaM2() const;  // the sensed cells' area
  double SensedShare() const;   // SensedAreaM2 / AreaM2, 0 for an empty plane
};

// Walls, floors and ceilings: MoPATD's structural elements, the only planes the model covers.
bool IsStructural(PlaneLabel label);

// The sensed share of the structural area of the given maps (all of a mission's, or a room's): Σ sensed / Σ area.
double StructuralSensedShare(const std::vector<PlaneThermalMap>& maps);

// The mission's thermal voxel model on its structural planes (MoPATD 58.4: "the 3D space ... discretised into
// voxels, each containing the average temperature of the points inside", restricted to the structural elements).
// A point belongs to the nearest structural plane within max_plane_distance_m whose polygon holds its projection.
// Scans are kept by id: adding a scan again replaces it (its poses moved), and new planes re-bin every scan. The
// result depends only on the planes and the set of scans, not on the order they came in (sums in scan-id order).
class ThermalVoxelModel {
 public:
  explicit ThermalVoxelModel(ThermalVoxelSettings settings = {});

  void SetPlanes(const std::vector<Plane>& planes);
  void AddScan(std::uint64_t scan_id, ThermalPoints points);  // replaces the scan's earlier points
  void RemoveScan(std::uint64_t scan_id);

  // One map per structural plane, in the order of the planes given.
  const std::vector<PlaneThermalMap>& Maps() const { return maps_; }
  const PlaneThermalMap* MapOf(std::uint32_t plane_id) const;
  double SensedShare() const { return StructuralSensedShare(maps_); }

 private:
  // One voxel's sums for one scan: Σw, Σw·t, Σw·t², count.
  struct CellSums {
    std::uint32_t map = 0;
    std::uint32_t cell = 0;
    double weight = 0.0;
    double weighted_c = 0.0;
    double weighted_c2 = 0.0;
    std::uint32_t count = 0;
  };
  std::vector<CellSums> BinScan(const ThermalPoints& points) const;
  void Rebuild();

  ThermalVoxelSettings settings_;
  std::vector<PlaneThermalMap> maps_;
  std::map<std::uint64_t, ThermalPoints> scans_;
  std::map<std::uint64_t, std::vector<CellSums>> binned_;
};

// The empty raster of one plane (no temperatures yet): its frame, polygon, extent and inside mask.
PlaneThermalMap EmptyThermalMap(const Plane& plane, const ThermalVoxelSettings& settings);

}  // namespace vantage::thermal_model
