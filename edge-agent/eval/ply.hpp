#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vantage::eval {

// Binary little-endian PLY with float x y z per vertex. Throws std::runtime_error on I/O failure.
void WritePly(const std::string& path, const std::vector<Eigen::Vector3d>& points);
// Reads what WritePly writes (binary little-endian, float x y z only); throws std::runtime_error otherwise.
std::vector<Eigen::Vector3d> ReadPly(const std::string& path);

}  // namespace vantage::eval
