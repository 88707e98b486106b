#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "replay/pcd.hpp"
#include "replay/pose_prior.hpp"
#include "replay/replay_folder.hpp"
#include "replay/scan_file.hpp"
#include "replay/xyz_text.hpp"
#include "support/error_of.hpp"

namespace vantage::replay {
namespace {

namespace fs = std::filesystem;

fs::path TempFile(const std::string& name, const std::string& bytes) {
  const fs::path path = fs::temp_directory_path() / ("vantage_replay_formats_" + name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return path;
}

using testing::ErrorOf;

TEST(Pcd, ReadsTheBunnyScans) {
  const PointCloud bun0 = ReadPcd("../shared/data/bunny/bun0.pcd");  // 0.7, seven fields
  ASSERT_EQ(bun0.size(), 397u);
  EXPECT_FALSE(bun0.has_intensity());
  EXPECT_LT((bun0.points[0] - Eigen::Vector3d(0.0054215998, 0.11349, 0.040748999)).norm(), 1e-9);
  const PointCloud bun4 = ReadScanFile("../shared/data/bunny/bun4.pcd");  // .5, x y z only
  ASSERT_EQ(bun4.size(), 361u);
  EXPECT_LT((bun4.points[1] - Eigen::Vector3d(0.051684, 0.12201, 0.066413)).norm(), 1e-9);
}

std::string BinaryPcd(std::size_t points_declared, const std::vector<std::array<float, 4>>& points) {
  std::string text =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity ring normal\nSIZE 4 4 4 4 1 4\nTYPE F F F F U F\n"
      "COUNT 1 1 1 1 1 3\nWIDTH " +
      std::to_string(points_declared) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
      std::to_string(points_declared) + "\nDATA binary\n";
  for (const auto& p : points) {
    char record[4 * 4 + 1 + 12] = {};
    std::memcpy(record, p.data(), 16);
    record[16] = 7;
    text.append(record, sizeof record);
  }
  return text;
}

TEST(Pcd, BinaryWithMixedFieldsAndHoles) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto path = TempFile(
      "binary.pcd", BinaryPcd(3, {{1.5f, -2.0f, 3.25f, 40.0f}, {nan, nan, nan, 0.0f}, {0.0f, 1.0f, 2.0f, 41.0f}}));
  const PointCloud cloud = ReadPcd(path.string());
  ASSERT_EQ(cloud.size(), 2u);  // the NaN hole is dropped
  EXPECT_EQ(cloud.points[0], Eigen::Vector3d(1.5, -2.0, 3.25));
  ASSERT_EQ(cloud.intensities.size(), 2u);
  EXPECT_EQ(cloud.intensities[1], 41.0f);
  fs::remove(path);
}

TEST(Pcd, ReadsBinaryCompressedAsPclWritesIt) {
  pcl::PointCloud<pcl::PointXYZI> written;
  for (int i = 0; i < 50; ++i) {
    pcl::PointXYZI point;
    point.x = 0.5f * static_cast<float>(i);
    point.y = -1.0f;
    point.z = 2.0f + 0.25f * static_cast<float>(i % 4);
    point.intensity = static_cast<float>(i);
    written.push_back(point);
  }
  const fs::path path = fs::temp_directory_path() / "vantage_replay_formats_compressed.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path.string(), written), 0);
  const PointCloud cloud = ReadPcd(path.string());
  ASSERT_EQ(cloud.size(), 50u);
  ASSERT_EQ(cloud.intensities.size(), 50u);
  EXPECT_EQ(cloud.points[7], Eigen::Vector3d(3.5, -1.0, 2.75));
  EXPECT_EQ(cloud.intensities[49], 49.0f);
  fs::remove(path);
}

TEST(Pcd, BrokenFilesNameTheFile) {
  // PCL reports the details of a bad header or a short file on stderr; the error says which file and the kind of
  // problem.
  auto path = TempFile("truncated.pcd", BinaryPcd(3, {{1, 2, 3, 4}}));
  std::string error = ErrorOf([&] { ReadPcd(path.string()); });
  EXPECT_NE(error.find(path.string() + ": the header declares 3 points (29 bytes each), more than the 29 bytes"),
            std::string::npos)
      << error;
  path = TempFile("fields.pcd", "VERSION .5\nFIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 0\nDATA ascii\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("lack x, y or z"), std::string::npos);
  path = TempFile("size.pcd", "VERSION .5\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  error = ErrorOf([&] { ReadPcd(path.string()); });
  EXPECT_NE(error.find(path.string() + ": the header's SIZE has 2 entries for 3 FIELDS"), std::string::npos) << error;
  path =
      TempFile("type.pcd", "VERSION .5\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("TYPE 'Q' is not I, U or F"), std::string::npos);
  path = TempFile("count.pcd", "VERSION .5\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nDATA ascii\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("neither WIDTH nor POINTS"), std::string::npos);
  path = TempFile("kind.pcd", "VERSION .5\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binarx\n1 2 3\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("DATA must be ascii, binary or binary_compressed"),
            std::string::npos);
  path = TempFile("ascii.pcd",
                  "VERSION .5\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n4 x 6\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("line 9: 'x' is not a number"), std::string::npos)
      << "PCL alone would read it as 0";
  path = TempFile("text.pcd", "hello\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("header line 1: unknown keyword 'hello'"), std::string::npos);
  // PCL would crash on these two.
  path = TempFile("nofields.pcd", "VERSION 0.7\nDATA ascii\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("header line 2: DATA before any FIELDS"), std::string::npos);
  path = TempFile("nodata.pcd", "VERSION 0.7\nFIELDS x y z\n");
  EXPECT_NE(ErrorOf([&] { ReadPcd(path.string()); }).find("the header ends without a DATA line"), std::string::npos);
  fs::remove(path);
  EXPECT_NE(ErrorOf([&] { ReadPcd("no/such/file.pcd"); }).find("no/such/file.pcd: cannot open"), std::string::npos);
  // Headers on which PCL threw std::out_of_range or read out of its buffers (found by fuzz_pcd_reader): this reader's
  // own error, naming the file.
  for (const std::string fuzzed : {"tests/fuzz/regressions/fuzz_pcd_reader/pcl_header_out_of_range",
                                   "tests/fuzz/regressions/fuzz_pcd_reader/pcl_fields_without_sizes",
                                   "tests/fuzz/regressions/fuzz_pcd_reader/pcl_unknown_data_kind"}) {
    EXPECT_EQ(ErrorOf([&] { ReadPcd(fuzzed); }).rfind(fuzzed + ": ", 0), 0u) << fuzzed;
  }
}

// PCL sizes its buffer from the header: these few bytes would ask it for exabytes, or wrap width × height to 1.
TEST(Pcd, DeclaredSizesTheFileCannotHoldAreRefusedBeforePclAllocates) {
  const std::string fields = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  const std::string point(12, '\0');
  struct Case {
    std::string name, header, expected;
  };
  const std::vector<Case> cases = {
      {"points.pcd", "WIDTH 1\nHEIGHT 1\nPOINTS 1000000000000\nDATA binary\n", "declares 1000000000000 points"},
      {"grid.pcd", "WIDTH 4294967296\nHEIGHT 4294967296\nPOINTS 1\nDATA binary\n", "declares 18446744073709551615"},
      {"ascii.pcd", "WIDTH 100000\nHEIGHT 1\nPOINTS 100000\nDATA ascii\n", "declares 100000 points"},
      {"lzf.pcd", "WIDTH 100000\nHEIGHT 1\nPOINTS 100000\nDATA binary_compressed\n", "declares 100000 points"},
      {"count.pcd", "WIDTH -1\nHEIGHT 1\nPOINTS 1\nDATA binary\n", "header line 6: '-1' is not a count"},
  };
  for (const Case& test : cases) {
    const fs::path path = TempFile(test.name, fields + test.header + point);
    const std::string error = ErrorOf([&] { ReadPcd(path.string()); });
    EXPECT_NE(error.find(path.string() + ": "), std::string::npos) << test.name << ": " << error;
    EXPECT_NE(error.find(test.expected), std::string::npos) << test.name << ": " << error;
    fs::remove(path);
  }
  const fs::path wide = TempFile("wide.pcd",
                                 "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 16\nTYPE F F F\nWIDTH 1\nPOINTS 1\n"
                                 "DATA binary\n" +
                                     std::string(24, '\0'));
  EXPECT_NE(ErrorOf([&] { ReadPcd(wide.string()); }).find("field 3 has SIZE 16"), std::string::npos);
  fs::remove(wide);
}

TEST(XyzText, CommentsSeparatorsCountLineAndIntensity) {
  auto path = TempFile("scan.pts", "3\n# a comment\n1 2 3 10\n\n4,5,6,11\n// another\n7\t8\t9\t12\t0 0 0\n");
  PointCloud cloud = ReadScanFile(path.string());
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.points[2], Eigen::Vector3d(7, 8, 9));
  ASSERT_EQ(cloud.intensities.size(), 3u);
  EXPECT_EQ(cloud.intensities[1], 11.0f);
  path = TempFile("scan.xyz", "1 2 3\n4 5 6 7\n");  // not every line has a fourth column: no intensity
  cloud = ReadXyzText(path.string());
  EXPECT_EQ(cloud.size(), 2u);
  EXPECT_FALSE(cloud.has_intensity());
  path = TempFile("bad.xyz", "1 2 3\n4 5\n");
  EXPECT_NE(ErrorOf([&] { ReadXyzText(path.string()); }).find("line 2: expected x y z, got 2 values"),
            std::string::npos);
  path = TempFile("words.xyz", "1 2 3\n1 2 three\n");
  EXPECT_NE(ErrorOf([&] { ReadXyzText(path.string()); }).find("line 2: not a list of numbers"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadScanFile("scan.las"); }).find("not a scan file"), std::string::npos);
  fs::remove(path);
}

TEST(PosePrior, EveryLayoutGivesTheSamePose) {
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.linear() = Eigen::AngleAxisd(30.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  expected.translation() = Eigen::Vector3d(1.0, 2.0, 0.0);
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const std::string row0 = std::to_string(c) + " " + std::to_string(-s) + " 0 1\n";
  const std::string row1 = std::to_string(s) + " " + std::to_string(c) + " 0 2\n0 0 1 0\n";
  const Eigen::Quaterniond q(expected.rotation());
  const std::vector<std::string> layouts = {row0 + row1 + "0 0 0 1\n", row0 + row1,
                                            "1, 2, 0, " + std::to_string(q.w()) + ", 0, 0, " + std::to_string(q.z()),
                                            "1 2 0\n0 0 30\n", "1 2 30"};
  for (const std::string& text : layouts) {
    const Eigen::Isometry3d pose = ParsePose(text, "test");
    EXPECT_LT((pose.matrix() - expected.matrix()).norm(), 1e-5) << text;
  }
  EXPECT_NE(ErrorOf([] { ParsePose("1 2 3 4", "p.pose"); }).find("p.pose: a pose has 16, 12, 7, 6 or 3 numbers, not 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParsePose("2 0 0 0 0 1 0 0 0 0 1 0", "p.pose"); }).find("not a rotation"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParsePose("0 0 0 2 0 0 0", "p.pose"); }).find("not a unit quaternion"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParsePose("1 2 yaw", "p.pose"); }).find("'yaw' is not a number"), std::string::npos);
  // KITTI's ground-truth file is a 4 × 4 matrix.
  const Eigen::Isometry3d kitti = ReadPoseFile("../shared/data/kitti_pair/T_target_source.txt");
  EXPECT_NEAR(kitti.translation().x(), 0.488882, 1e-9);
}

TEST(PosePrior, CsvInFileOrderWithClearErrors) {
  auto path = TempFile("poses.csv", "scan,x,y,z,qw,qx,qy,qz\nscan10.ply,1,2,3,1,0,0,0\nscan2,0,0,0,0,0,0,1\n");
  const auto poses = ReadPoseCsv(path.string());
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].first, "scan10.ply");
  EXPECT_EQ(poses[0].second.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(poses[1].second.linear()(0, 0), -1.0, 1e-12);
  path = TempFile("planar.csv", "scan,x,y,yaw_deg\r\na,1,2,90\r\n");
  EXPECT_NEAR(ReadPoseCsv(path.string())[0].second.linear()(1, 0), 1.0, 1e-12);
  path = TempFile("bad_header.csv", "name,x,y\n");
  EXPECT_NE(ErrorOf([&] { ReadPoseCsv(path.string()); }).find("line 1: the header must be"), std::string::npos);
  path = TempFile("short.csv", "scan,x,y,yaw_deg\na,1,2,3\nb,1,2\n");
  EXPECT_NE(ErrorOf([&] { ReadPoseCsv(path.string()); }).find("line 3: expected 4 columns, got 3"), std::string::npos);
  path = TempFile("twice.csv", "scan,x,y,yaw_deg\na,1,2,3\na,1,2,3\n");
  EXPECT_NE(ErrorOf([&] { ReadPoseCsv(path.string()); }).find("line 3: scan 'a' appears twice"), std::string::npos);
  fs::remove(path);
}

TEST(ReplayFolder, NaturalOrder) {
  EXPECT_TRUE(NaturalLess("scan2.ply", "scan10.ply"));
  EXPECT_FALSE(NaturalLess("scan10.ply", "scan2.ply"));
  EXPECT_TRUE(NaturalLess("scan002.ply", "scan3.ply"));
  EXPECT_TRUE(NaturalLess("a.ply", "b.ply"));
  EXPECT_TRUE(NaturalLess("scan", "scan1"));
  EXPECT_FALSE(NaturalLess("scan1", "scan1"));
}

}  // namespace
}  // namespace vantage::replay
