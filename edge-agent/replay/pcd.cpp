#include "replay/pcd.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

// PCL's PCD reader knows every variant of the format (ascii, binary, binary_compressed, versions .5 and 0.7); its
// headers are heavy, so they stay in this file.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

namespace vantage::replay {
namespace {

template <class Value>
double Load(const std::uint8_t* bytes) {
  Value value;
  std::memcpy(&value, bytes, sizeof value);
  return static_cast<double>(value);
}

double Decode(const std::uint8_t* bytes, std::uint8_t datatype) {
  using Type = pcl::PCLPointField::PointFieldTypes;
  switch (datatype) {
    case Type::INT8:
      return Load<std::int8_t>(bytes);
    case Type::UINT8:
      return Load<std::uint8_t>(bytes);
    case Type::INT16:
      return Load<std::int16_t>(bytes);
    case Type::UINT16:
      return Load<std::uint16_t>(bytes);
    case Type::INT32:
      return Load<std::int32_t>(bytes);
    case Type::UINT32:
      return Load<std::uint32_t>(bytes);
    case Type::INT64:
      return Load<std::int64_t>(bytes);
    case Type::UINT64:
      return Load<std::uint64_t>(bytes);
    case Type::FLOAT32:
      return Load<float>(bytes);
    case Type::FLOAT64:
      return Load<double>(bytes);
    default:
      throw std::runtime_error("PCD field of unknown type " + std::to_string(datatype));
  }
}

const pcl::PCLPointField* Find(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

}  // namespace

PointCloud ReadPcd(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": cannot open");
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 stored;
  // PCL reports what it found wrong on stderr and only returns a code; the message here names the file.
  if (reader.read(path, stored) < 0) {
    throw std::runtime_error(path + ": not a PCD file PCL can read (bad header, or fewer points than it declares)");
  }
  const pcl::PCLPointField* x = Find(stored, "x");
  const pcl::PCLPointField* y = Find(stored, "y");
  const pcl::PCLPointField* z = Find(stored, "z");
  if (!x || !y || !z) throw std::runtime_error(path + ": the FIELDS lack x, y or z");
  const pcl::PCLPointField* intensity = Find(stored, "intensity");

  const std::size_t count = static_cast<std::size_t>(stored.width) * stored.height;
  if (stored.data.size() < count * stored.point_step) {
    throw std::runtime_error(path + ": the file is truncated (" + std::to_string(count) + " points declared)");
  }
  PointCloud cloud;
  cloud.points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* record = stored.data.data() + i * stored.point_step;
    const Eigen::Vector3d point(Decode(record + x->offset, x->datatype), Decode(record + y->offset, y->datatype),
                                Decode(record + z->offset, z->datatype));
    if (!point.allFinite()) continue;  // the holes of organized clouds
    cloud.points.push_back(point);
    if (intensity) {
      cloud.intensities.push_back(static_cast<float>(Decode(record + intensity->offset, intensity->datatype)));
    }
  }
  return cloud;
}

}  // namespace vantage::replay
