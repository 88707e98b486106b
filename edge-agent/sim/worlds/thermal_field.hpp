#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/mesh.hpp"

namespace vantage::sim {

// A line along which a surface is colder or warmer than its base temperature, e.g. the joint of an exterior wall
// with the floor slab or the ceiling (a thermal bridge). The change decays as a Gaussian of the distance to the line.
struct ThermalLine {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
  double delta_k = -3.0;
  double width_m = 0.25;  // the Gaussian's sigma
};

// A spot of changed temperature on the surfaces around it: the cold halo of a window, the warm plume of a radiator.
struct ThermalSpot {
  Eigen::Vector3d centre;
  double delta_k = 3.0;
  double radius_m = 0.6;  // the Gaussian's sigma
};

// The surface temperature of a world: a base per triangle plus lines and spots that act on the building's envelope
// (walls, floor, ceiling, columns, beams); other objects keep their base temperature.
struct ThermalField {
  std::vector<float> base_k;  // per triangle
  std::vector<ThermalLine> lines;
  std::vector<ThermalSpot> spots;

  double TemperatureK(const TriangleMesh& mesh, std::size_t triangle, const Eigen::Vector3d& point) const;
};

// The same base temperature everywhere, nothing else.
ThermalField UniformThermalField(const TriangleMesh& mesh, double temperature_k);

}  // namespace vantage::sim
