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

// A planted anomaly with sharp edges: a rectangle on the surface it lies on (a thermal bridge, a radiator, a damp
// patch) that is delta_k colder or warmer than that surface. `size_m` is [w, h]: w along the horizontal in-plane
// axis (z × normal; for a floor or ceiling patch, the world's x projected onto it), h along the other in-plane axis
// (normal × horizontal). It acts on surfaces of any class whose plane it lies in: within `thickness_m` of its plane
// and facing along ±normal (|cos| ≥ 0.9).
struct ThermalPatch {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // need not be unit; not zero
  Eigen::Vector2d size_m = Eigen::Vector2d(1.0, 1.0);
  double delta_k = -4.0;
  double thickness_m = 0.05;

  // The in-plane unit axes of w and h.
  Eigen::Vector3d HorizontalAxis() const;
  Eigen::Vector3d OtherAxis() const;
  bool Covers(const Eigen::Vector3d& point, const Eigen::Vector3d& surface_normal) const;
  double AreaM2() const { return size_m.x() * size_m.y(); }
};

// The surface temperature of a world: a base per triangle plus lines and spots that act on the building's envelope
// (walls, floor, ceiling, columns, beams), and patches that act on the surface they lie on; other objects keep
// their base temperature. A world's patches are its planted anomalies, with their true centres and sizes.
struct ThermalField {
  std::vector<float> base_k;  // per triangle
  std::vector<ThermalLine> lines;
  std::vector<ThermalSpot> spots;
  std::vector<ThermalPatch> patches;

  double TemperatureK(const TriangleMesh& mesh, std::size_t triangle, const Eigen::Vector3d& point) const;
};

// The same base temperature everywhere, nothing else.
ThermalField UniformThermalField(const TriangleMesh& mesh, double temperature_k);

}  // namespace vantage::sim
