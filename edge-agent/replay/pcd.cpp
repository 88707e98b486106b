#include "replay/pcd.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vantage::replay {
namespace {

struct Field {
  std::string name;
  std::size_t size = 4;
  char type = 'F';
  std::size_t count = 1;
  std::size_t offset = 0;  // bytes into a binary record
  std::size_t column = 0;  // first value of this field in an ascii line
};

double Decode(const char* bytes, const Field& field) {
  const auto load = [&](auto value) {
    std::memcpy(&value, bytes, sizeof value);
    return static_cast<double>(value);
  };
  switch (field.type) {
    case 'F':
      return field.size == 8 ? load(double{}) : load(float{});
    case 'I':
      switch (field.size) {
        case 1:
          return load(std::int8_t{});
        case 2:
          return load(std::int16_t{});
        case 4:
          return load(std::int32_t{});
        default:
          return load(std::int64_t{});
      }
    default:
      switch (field.size) {
        case 1:
          return load(std::uint8_t{});
        case 2:
          return load(std::uint16_t{});
        case 4:
          return load(std::uint32_t{});
        default:
          return load(std::uint64_t{});
      }
  }
}

}  // namespace

PointCloud ReadPcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<Field> fields;
  std::optional<std::size_t> points;
  std::size_t width = 0, height = 1;
  std::string data;
  std::string line;
  std::size_t line_number = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": header line " + std::to_string(line_number) + ": " + what);
  };
  while (data.empty()) {
    if (!std::getline(in, line)) {
      throw std::runtime_error(path + ": the header ends without a DATA line (not a PCD file?)");
    }
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    std::vector<std::string> values;
    for (std::string word; words >> word;) values.push_back(word);
    const auto numbers = [&]() {
      std::vector<std::size_t> out;
      for (const std::string& value : values) {
        std::size_t used = 0;
        unsigned long number = 0;
        try {
          number = std::stoul(value, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != value.size()) fail(keyword + " value '" + value + "' is not a count");
        out.push_back(number);
      }
      if (out.size() != fields.size() && keyword != "WIDTH" && keyword != "HEIGHT" && keyword != "POINTS") {
        fail(keyword + " has " + std::to_string(out.size()) + " values for " + std::to_string(fields.size()) +
             " fields");
      }
      return out;
    };
    if (keyword == "VERSION" || keyword == "VIEWPOINT") {
      continue;  // the viewpoint is not applied: points stay as stored, in the scanner frame
    } else if (keyword == "FIELDS" || keyword == "COLUMNS") {
      for (const std::string& name : values) fields.push_back({name});
    } else if (keyword == "SIZE") {
      const auto sizes = numbers();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (sizes[i] != 1 && sizes[i] != 2 && sizes[i] != 4 && sizes[i] != 8) fail("SIZE must be 1, 2, 4 or 8");
        fields[i].size = sizes[i];
      }
    } else if (keyword == "TYPE") {
      if (values.size() != fields.size()) fail("TYPE has " + std::to_string(values.size()) + " values");
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (values[i] != "F" && values[i] != "I" && values[i] != "U") fail("TYPE '" + values[i] + "' is not F, I or U");
        fields[i].type = values[i][0];
      }
    } else if (keyword == "COUNT") {
      const auto counts = numbers();
      for (std::size_t i = 0; i < fields.size(); ++i) fields[i].count = counts[i];
    } else if (keyword == "WIDTH") {
      width = numbers().at(0);
    } else if (keyword == "HEIGHT") {
      height = numbers().at(0);
    } else if (keyword == "POINTS") {
      points = numbers().at(0);
    } else if (keyword == "DATA") {
      if (values.empty()) fail("DATA needs ascii or binary");
      data = values[0];
    } else {
      fail("unknown keyword '" + keyword + "'");
    }
  }
  if (data == "binary_compressed") fail("DATA binary_compressed is not supported (save as binary or ascii)");
  if (data != "ascii" && data != "binary") fail("unknown DATA '" + data + "'");
  const std::size_t count = points.value_or(width * height);
  std::size_t stride = 0, columns = 0;
  for (Field& field : fields) {
    if (field.type == 'F' && field.size != 4 && field.size != 8) fail("a float field must have SIZE 4 or 8");
    field.offset = stride;
    field.column = columns;
    stride += field.size * field.count;
    columns += field.count;
  }
  const auto find = [&](const std::string& name) -> const Field* {
    for (const Field& field : fields) {
      if (field.name == name) return &field;
    }
    return nullptr;
  };
  const Field* x = find("x");
  const Field* y = find("y");
  const Field* z = find("z");
  if (!x || !y || !z) throw std::runtime_error(path + ": the FIELDS lack x, y or z");
  const Field* intensity = find("intensity");

  PointCloud cloud;
  cloud.points.reserve(count);
  const auto keep = [&](double px, double py, double pz, double value) {
    if (!std::isfinite(px) || !std::isfinite(py) || !std::isfinite(pz)) return;
    cloud.points.emplace_back(px, py, pz);
    if (intensity) cloud.intensities.push_back(static_cast<float>(value));
  };
  const auto point_error = [&](std::size_t index, const std::string& what) {
    throw std::runtime_error(path + ": point " + std::to_string(index) + " of " + std::to_string(count) + ": " + what);
  };
  if (data == "binary") {
    std::vector<char> block(stride * count);
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got != block.size()) point_error(got / std::max<std::size_t>(stride, 1), "the file is truncated");
    for (std::size_t i = 0; i < count; ++i) {
      const char* record = block.data() + i * stride;
      keep(Decode(record + x->offset, *x), Decode(record + y->offset, *y), Decode(record + z->offset, *z),
           intensity ? Decode(record + intensity->offset, *intensity) : 0.0);
    }
  } else {
    std::vector<double> values(columns);
    for (std::size_t i = 0; i < count; ++i) {
      if (!std::getline(in, line)) point_error(i, "the file is truncated");
      std::istringstream words(line);
      for (std::size_t c = 0; c < columns; ++c) {
        std::string word;
        if (!(words >> word)) point_error(i, "expected " + std::to_string(columns) + " values");
        // PCL writes nan for missing points; strtod reads it (and inf) where a stream would not.
        char* end = nullptr;
        values[c] = std::strtod(word.c_str(), &end);
        if (end != word.c_str() + word.size()) point_error(i, "'" + word + "' is not a number");
      }
      keep(values[x->column], values[y->column], values[z->column], intensity ? values[intensity->column] : 0.0);
    }
  }
  return cloud;
}

}  // namespace vantage::replay
