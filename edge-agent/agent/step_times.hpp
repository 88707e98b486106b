#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace vantage::agent {

// What one drive-and-scan step took in simulated time (the drivers' figures, which a real robot would spend) beside
// the computer's time. The agent appends one row per scan taken, restarts and rescans included, so vantage-eval can
// report the mission's duration; the scan header does not carry these. Header-only: the evaluator reads what the
// agent writes without linking the agent.
struct StepTimes {
  std::uint32_t sequence = 0;
  std::string scan_id;
  std::uint64_t points = 0;
  double drive_m = 0.0;
  double drive_s = 0.0;  // simulated
  bool reached = true;
  double scan_s = 0.0;  // simulated
  double wall_drive_s = 0.0;
  double wall_scan_s = 0.0;
};

inline constexpr const char* kStepTimesHeader =
    "sequence,scan_id,points,drive_m,drive_s,reached,scan_s,wall_drive_s,wall_scan_s";

inline std::string StepTimesRow(const StepTimes& step) {
  char row[256];
  std::snprintf(row, sizeof row, "%u,%s,%llu,%.6f,%.6f,%d,%.6f,%.6f,%.6f", step.sequence, step.scan_id.c_str(),
                static_cast<unsigned long long>(step.points), step.drive_m, step.drive_s, step.reached ? 1 : 0,
                step.scan_s, step.wall_drive_s, step.wall_scan_s);
  return row;
}

// Appends a row, writing the header first when the file is new; throws std::runtime_error when it cannot write.
inline void AppendStepTimes(const std::filesystem::path& path, const StepTimes& step) {
  const bool fresh = !std::filesystem::exists(path) || std::filesystem::file_size(path) == 0;
  std::ofstream out(path, std::ios::app);
  if (fresh) out << kStepTimesHeader << '\n';
  out << StepTimesRow(step) << '\n';
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": cannot append step times");
}

// Throws std::runtime_error naming the file and line on a malformed file.
inline std::vector<StepTimes> ReadStepTimes(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || line != kStepTimesHeader) {
    throw std::runtime_error(path.string() + ": line 1: expected the header '" + kStepTimesHeader + "'");
  }
  std::vector<StepTimes> steps;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    const std::string where = path.string() + ": line " + std::to_string(number);
    if (fields.size() != 9)
      throw std::runtime_error(where + ": expected 9 columns, got " + std::to_string(fields.size()));
    try {
      StepTimes step;
      step.sequence = static_cast<std::uint32_t>(std::stoul(fields[0]));
      step.scan_id = fields[1];
      step.points = std::stoull(fields[2]);
      step.drive_m = std::stod(fields[3]);
      step.drive_s = std::stod(fields[4]);
      step.reached = fields[5] == "1";
      step.scan_s = std::stod(fields[6]);
      step.wall_drive_s = std::stod(fields[7]);
      step.wall_scan_s = std::stod(fields[8]);
      steps.push_back(step);
    } catch (const std::logic_error&) {
      throw std::runtime_error(where + ": not a number where one is expected");
    }
  }
  return steps;
}

}  // namespace vantage::agent
