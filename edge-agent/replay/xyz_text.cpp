#include "replay/xyz_text.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace vantage::replay {
namespace {

// Splits on spaces, tabs and commas; false when a field is not a number.
bool ParseNumbers(const std::string& line, std::vector<double>& values) {
  values.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r')) ++i;
    if (i == line.size()) break;
    double value = 0.0;
    const auto [end, error] = std::from_chars(line.data() + i, line.data() + line.size(), value);
    if (error != std::errc() ||
        (end != line.data() + line.size() && *end != ' ' && *end != '\t' && *end != ',' && *end != '\r')) {
      return false;
    }
    values.push_back(value);
    i = static_cast<std::size_t>(end - line.data());
  }
  return true;
}

}  // namespace

PointCloud ReadXyzText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  PointCloud cloud;
  bool every_line_has_intensity = true;
  std::vector<double> values;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line.compare(first, 2, "//") == 0) continue;
    const auto fail = [&](const std::string& what) {
      throw std::runtime_error(path + ": line " + std::to_string(line_number) + ": " + what);
    };
    if (!ParseNumbers(line, values)) fail("not a list of numbers: '" + line.substr(0, 80) + "'");
    if (values.size() == 1 && cloud.empty() && line_number == 1) continue;  // a PTS point count
    if (values.size() < 3) fail("expected x y z, got " + std::to_string(values.size()) + " values");
    if (!std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2])) continue;
    cloud.points.emplace_back(values[0], values[1], values[2]);
    every_line_has_intensity = every_line_has_intensity && values.size() >= 4;
    if (every_line_has_intensity) cloud.intensities.push_back(static_cast<float>(values[3]));
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  if (!every_line_has_intensity) cloud.intensities.clear();
  return cloud;
}

}  // namespace vantage::replay
