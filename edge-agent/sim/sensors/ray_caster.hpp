#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/mesh.hpp"

// Embree's handles, forward-declared so users of the ray caster do not include Embree.
typedef struct RTCDeviceTy* RTCDevice;
typedef struct RTCSceneTy* RTCScene;

namespace vantage::sim {

struct RayHit {
  bool hit = false;
  double distance_m = 0.0;
  std::uint32_t triangle = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit geometric normal of the triangle hit
};

// One ray of a batch. Small (12 bytes) because a sweep casts millions of rays and writing the records costs more than
// tracing them; the triangle's normal is in RayCaster::unit_normals().
struct BatchHit {
  float distance_m;
  std::uint32_t triangle;
  bool hit;
};

// Embree 3 scene over a world's mesh, built once; casting is thread-safe.
class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  RayHit Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_distance_m) const;
  // Casts one ray per direction (unit vectors) from a common origin, in parallel.
  std::vector<BatchHit> CastFan(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3f>& directions,
                                double max_distance_m) const;
  // Casts `count` rays from a common origin on the calling thread, in coherent packets, into `hits`. Neighbouring
  // directions should be neighbours in the array: packets of 16 consecutive rays are traced together.
  void CastBatch(const Eigen::Vector3d& origin, const Eigen::Vector3f* directions, std::size_t count,
                 double max_distance_m, BatchHit* hits) const;
  // The class of each triangle of the mesh the scene was built from, so a hit's class is known without the mesh.
  const std::vector<SurfaceClass>& classes() const { return classes_; }
  // The unit normal of each triangle, towards the side its vertices turn counter-clockwise on (the exposed side).
  const std::vector<Eigen::Vector3d>& unit_normals() const { return unit_normals_; }
  // The mesh's own reflectance of single triangles (TriangleMesh::reflectance).
  const std::vector<float>& reflectance() const { return reflectance_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<SurfaceClass> classes_;
  std::vector<Eigen::Vector3d> unit_normals_;
  std::vector<float> reflectance_;
};

}  // namespace vantage::sim
