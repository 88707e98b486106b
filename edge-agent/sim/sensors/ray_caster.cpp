#include "sim/sensors/ray_caster.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "sim/sensors/huge_pages.hpp"

namespace vantage::sim {
namespace {

RTCRayHit MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3f& direction, double max_distance_m) {
  RTCRayHit ray{};
  ray.ray.org_x = static_cast<float>(origin.x());
  ray.ray.org_y = static_cast<float>(origin.y());
  ray.ray.org_z = static_cast<float>(origin.z());
  ray.ray.dir_x = direction.x();
  ray.ray.dir_y = direction.y();
  ray.ray.dir_z = direction.z();
  ray.ray.tnear = 0.0f;
  ray.ray.tfar = static_cast<float>(max_distance_m);
  ray.ray.mask = 0xFFFFFFFFu;
  ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return ray;
}

RayHit ToHit(const RTCRayHit& ray) {
  RayHit hit;
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.hit = true;
  hit.distance_m = ray.ray.tfar;
  hit.triangle = ray.hit.primID;
  hit.normal = Eigen::Vector3d(ray.hit.Ng_x, ray.hit.Ng_y, ray.hit.Ng_z).normalized();
  return hit;
}

}  // namespace

RayCaster::RayCaster(const TriangleMesh& mesh) : classes_(mesh.classes), reflectance_(mesh.reflectance) {
  unit_normals_.reserve(mesh.triangle_count());
  for (const auto& triangle : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[triangle[0]];
    unit_normals_.push_back((mesh.vertices[triangle[1]] - a).cross(mesh.vertices[triangle[2]] - a).normalized());
  }
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    throw std::runtime_error("embree: cannot create a device (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = mesh.triangles[i][k];
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
}

RayCaster::~RayCaster() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

RayHit RayCaster::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_distance_m) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit ray = MakeRay(origin, direction.normalized().cast<float>(), max_distance_m);
  rtcIntersect1(scene_, &context, &ray);
  return ToHit(ray);
}

std::vector<BatchHit> RayCaster::CastFan(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3f>& directions,
                                         double max_distance_m) const {
  std::vector<BatchHit> hits;
  hits.reserve(directions.size());
  AdviseHugePages(hits.data(), directions.size() * sizeof(BatchHit));
  hits.resize(directions.size());
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (directions.size() + kChunk - 1) / kChunk;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t chunk = range.begin(); chunk < range.end(); ++chunk) {
      const std::size_t begin = chunk * kChunk;
      CastBatch(origin, directions.data() + begin, std::min(kChunk, directions.size() - begin), max_distance_m,
                hits.data() + begin);
    }
  });
  return hits;
}

void RayCaster::CastBatch(const Eigen::Vector3d& origin, const Eigen::Vector3f* directions, std::size_t count,
                          double max_distance_m, BatchHit* hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  constexpr std::size_t kPacket = 16;
  const float org_x = static_cast<float>(origin.x()), org_y = static_cast<float>(origin.y()),
              org_z = static_cast<float>(origin.z()), tfar = static_cast<float>(max_distance_m);
  alignas(64) RTCRayHit16 rays;
  alignas(64) int valid[kPacket];
  for (std::size_t begin = 0; begin < count; begin += kPacket) {
    const std::size_t active_count = std::min(kPacket, count - begin);
    for (std::size_t k = 0; k < kPacket; ++k) {
      const bool active = k < active_count;
      valid[k] = active ? -1 : 0;
      const Eigen::Vector3f& direction = directions[active ? begin + k : begin];
      rays.ray.org_x[k] = org_x;
      rays.ray.org_y[k] = org_y;
      rays.ray.org_z[k] = org_z;
      rays.ray.dir_x[k] = direction.x();
      rays.ray.dir_y[k] = direction.y();
      rays.ray.dir_z[k] = direction.z();
      rays.ray.tnear[k] = 0.0f;
      rays.ray.tfar[k] = tfar;
      rays.ray.mask[k] = 0xFFFFFFFFu;
      rays.ray.time[k] = 0.0f;
      rays.ray.flags[k] = 0;
      rays.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rays.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene_, &context, &rays);
    for (std::size_t k = 0; k < active_count; ++k) {
      BatchHit& hit = hits[begin + k];
      if (rays.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID) {
        hit = {rays.ray.tfar[k], rays.hit.primID[k], true};
        continue;
      }
      // The packet kernel is not watertight on shared edges (about 1 ray in 7000 slips through); the single-ray
      // kernel with the robust scene flag is, so misses get a second look.
      RTCIntersectContext single;
      rtcInitIntersectContext(&single);
      RTCRayHit ray = MakeRay(origin, directions[begin + k], max_distance_m);
      rtcIntersect1(scene_, &single, &ray);
      const bool again = ray.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      hit = {again ? ray.ray.tfar : 0.0f, again ? ray.hit.primID : 0u, again};
    }
  }
}

}  // namespace vantage::sim
