#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage {

// What a PLY file holds that Vantage uses: its vertices (as points, with an intensity-like scalar when present) and,
// for meshes, its faces as vertex index lists.
struct PlyData {
  PointCloud vertices;
  std::vector<std::vector<std::uint32_t>> faces;
};

// Reads a PLY file: ascii, binary_little_endian or binary_big_endian; vertex x y z of any scalar type; `intensity` or
// `scalar_intensity` when present; faces from `vertex_indices` (or `vertex_index`). Other elements and properties are
// skipped. Throws std::runtime_error naming the file and the header line or element where it went wrong.
PlyData ReadPlyData(const std::string& path);
// The vertices only.
PointCloud ReadPly(const std::string& path);

// Binary little-endian, float x y z per vertex, plus float intensity when the cloud has one per point.
void WritePly(const std::string& path, const PointCloud& cloud, const std::string& comment = "");

}  // namespace vantage
