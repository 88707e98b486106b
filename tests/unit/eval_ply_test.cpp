#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "eval/ply.hpp"

namespace vantage::eval {
namespace {

TEST(Ply, RoundTripKeepsFloatPrecision) {
  const auto path = std::filesystem::temp_directory_path() / "vantage_eval_ply_test.ply";
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 1000; ++i) points.emplace_back(i * 0.013, -i * 0.007, 1.0 + i * 1e-4);
  WritePly(path.string(), points);
  const auto back = ReadPly(path.string());
  ASSERT_EQ(back.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT((back[i] - points[i]).norm(), 1e-5);
  // 12 bytes per point after the header.
  std::ifstream in(path, std::ios::binary);
  std::string header;
  for (std::string line; std::getline(in, line) && line != "end_header";) header += line + "\n";
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(path), header.size() + std::string("end_header\n").size() + 12 * points.size());
  std::filesystem::remove(path);
}

TEST(Ply, TruncatedFileIsRejected) {
  const auto path = std::filesystem::temp_directory_path() / "vantage_eval_ply_truncated.ply";
  WritePly(path.string(), {{1, 2, 3}, {4, 5, 6}});
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 4);
  EXPECT_THROW(ReadPly(path.string()), std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vantage::eval
