#include "replay/pose_prior.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "vantage/geometry/angles.hpp"

namespace vantage::replay {
namespace {

std::vector<double> Numbers(std::string text, const std::string& where) {
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream words(text);
  std::vector<double> values;
  for (std::string word; words >> word;) {
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(value)) {
      throw std::runtime_error(where + ": '" + word + "' is not a number");
    }
    values.push_back(value);
  }
  return values;
}

Eigen::Isometry3d FromRotation(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                               const std::string& where) {
  // Written matrices carry a few digits only: accept a nearly orthonormal one and make it exact.
  if ((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-3 || rotation.determinant() < 0) {
    throw std::runtime_error(where + ": the rotation part is not a rotation");
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
  pose.translation() = translation;
  return pose;
}

Eigen::Isometry3d FromQuaternion(double x, double y, double z, double qw, double qx, double qy, double qz,
                                 const std::string& where) {
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  if (std::abs(q.norm() - 1.0) > 1e-3) throw std::runtime_error(where + ": the quaternion is not a unit quaternion");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

Eigen::Isometry3d FromYaw(double x, double y, double yaw_deg) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(Radians(yaw_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, 0.0);
  return pose;
}

}  // namespace

Eigen::Isometry3d ParsePose(const std::string& text, const std::string& where) {
  const std::vector<double> v = Numbers(text, where);
  switch (v.size()) {
    case 16:
      if (std::abs(v[12]) > 1e-9 || std::abs(v[13]) > 1e-9 || std::abs(v[14]) > 1e-9 || std::abs(v[15] - 1) > 1e-9) {
        throw std::runtime_error(where + ": the last row of a 4 x 4 pose must be 0 0 0 1");
      }
      [[fallthrough]];
    case 12: {
      Eigen::Matrix3d rotation;
      rotation << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
      return FromRotation(rotation, Eigen::Vector3d(v[3], v[7], v[11]), where);
    }
    case 7:
      return FromQuaternion(v[0], v[1], v[2], v[3], v[4], v[5], v[6], where);
    case 6: {
      const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(Radians(v[5]), Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(Radians(v[4]), Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(Radians(v[3]), Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
      return FromRotation(rotation, Eigen::Vector3d(v[0], v[1], v[2]), where);
    }
    case 3:
      return FromYaw(v[0], v[1], v[2]);
    default:
      throw std::runtime_error(where + ": a pose has 16, 12, 7, 6 or 3 numbers, not " + std::to_string(v.size()));
  }
}

Eigen::Isometry3d ReadPoseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return ParsePose(text.str(), path);
}

std::vector<std::pair<std::string, Eigen::Isometry3d>> ReadPoseCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty, expected a header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> columns;
  {
    std::istringstream header(line);
    for (std::string column; std::getline(header, column, ',');) {
      column.erase(0, column.find_first_not_of(" \t"));
      column.erase(column.find_last_not_of(" \t") + 1);
      columns.push_back(column);
    }
  }
  const std::vector<std::string> full = {"scan", "x", "y", "z", "qw", "qx", "qy", "qz"};
  const std::vector<std::string> planar = {"scan", "x", "y", "yaw_deg"};
  if (columns != full && columns != planar) {
    throw std::runtime_error(path + ": line 1: the header must be 'scan,x,y,z,qw,qx,qy,qz' or 'scan,x,y,yaw_deg'");
  }
  std::vector<std::pair<std::string, Eigen::Isometry3d>> poses;
  for (std::size_t line_number = 2; std::getline(in, line); ++line_number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = path + ": line " + std::to_string(line_number);
    const std::size_t comma = line.find(',');
    if (comma == std::string::npos)
      throw std::runtime_error(where + ": expected " + std::to_string(columns.size()) + " columns");
    std::string scan = line.substr(0, comma);
    scan.erase(0, scan.find_first_not_of(" \t"));
    scan.erase(scan.find_last_not_of(" \t") + 1);
    const std::vector<double> v = Numbers(line.substr(comma + 1), where);
    if (v.size() + 1 != columns.size()) {
      throw std::runtime_error(where + ": expected " + std::to_string(columns.size()) + " columns, got " +
                               std::to_string(v.size() + 1));
    }
    if (scan.empty()) throw std::runtime_error(where + ": the scan column is empty");
    for (const auto& [name, pose] : poses) {
      if (name == scan) throw std::runtime_error(where + ": scan '" + scan + "' appears twice");
    }
    poses.emplace_back(scan, columns == full ? FromQuaternion(v[0], v[1], v[2], v[3], v[4], v[5], v[6], where)
                                             : FromYaw(v[0], v[1], v[2]));
  }
  return poses;
}

}  // namespace vantage::replay
