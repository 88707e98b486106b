#include "eval/ply.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace vantage::eval {

static_assert(std::endian::native == std::endian::little, "the PLY writer assumes a little-endian host");

void WritePly(const std::string& path, const std::vector<Eigen::Vector3d>& points) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "ply\nformat binary_little_endian 1.0\ncomment vantage combined cloud, mission frame\nelement vertex "
      << points.size() << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  std::vector<float> buffer;
  buffer.reserve(points.size() * 3);
  for (const Eigen::Vector3d& point : points) {
    for (int k = 0; k < 3; ++k) buffer.push_back(static_cast<float>(point[k]));
  }
  out.write(reinterpret_cast<const char*>(buffer.data()), static_cast<std::streamsize>(buffer.size() * sizeof(float)));
  if (!out) throw std::runtime_error("short write to " + path);
}

std::vector<Eigen::Vector3d> ReadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::size_t count = 0;
  int properties = 0;
  bool binary_little_endian = false;
  while (std::getline(in, line) && line != "end_header") {
    if (line == "format binary_little_endian 1.0") binary_little_endian = true;
    if (line.rfind("element vertex ", 0) == 0) count = std::stoull(line.substr(15));
    if (line.rfind("property float ", 0) == 0) ++properties;
  }
  if (line != "end_header" || !binary_little_endian || properties != 3) {
    throw std::runtime_error(path + " is not a binary little-endian PLY with float x y z");
  }
  std::vector<float> buffer(count * 3);
  in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(buffer.size() * sizeof(float)));
  if (static_cast<std::size_t>(in.gcount()) != buffer.size() * sizeof(float)) {
    throw std::runtime_error(path + " is truncated");
  }
  std::vector<Eigen::Vector3d> points(count);
  for (std::size_t i = 0; i < count; ++i)
    points[i] = Eigen::Vector3d(buffer[3 * i], buffer[3 * i + 1], buffer[3 * i + 2]);
  return points;
}

}  // namespace vantage::eval
