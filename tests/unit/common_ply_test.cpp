#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "vantage/wire/ply.hpp"

namespace vantage {
namespace {

std::filesystem::path TempPath(const std::string& name) { return std::filesystem::temp_directory_path() / name; }

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

std::string ErrorOf(const std::filesystem::path& path) {
  try {
    ReadPlyData(path.string());
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(Ply, RoundTripKeepsFloatPrecision) {
  const auto path = TempPath("vantage_common_ply_roundtrip.ply");
  PointCloud cloud;
  for (int i = 0; i < 1000; ++i) cloud.points.emplace_back(i * 0.013, -i * 0.007, 1.0 + i * 1e-4);
  WritePly(path.string(), cloud, "test cloud");
  const PointCloud back = ReadPly(path.string());
  ASSERT_EQ(back.size(), cloud.size());
  EXPECT_FALSE(back.has_intensity());
  for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_LT((back.points[i] - cloud.points[i]).norm(), 1e-5);
  // Binary little-endian, 12 bytes per point after the header.
  std::ifstream in(path, std::ios::binary);
  std::string header;
  for (std::string line; std::getline(in, line) && line != "end_header";) header += line + "\n";
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(path), header.size() + std::string("end_header\n").size() + 12 * cloud.size());
  std::filesystem::remove(path);
}

TEST(Ply, RoundTripKeepsIntensity) {
  const auto path = TempPath("vantage_common_ply_intensity.ply");
  PointCloud cloud;
  cloud.points = {{1, 2, 3}, {4, 5, 6}};
  cloud.intensities = {0.25f, 0.75f};
  WritePly(path.string(), cloud);
  const PointCloud back = ReadPly(path.string());
  ASSERT_EQ(back.intensities.size(), 2u);
  EXPECT_EQ(back.intensities[1], 0.75f);
  std::filesystem::remove(path);
}

TEST(Ply, AsciiMeshWithExtraPropertiesAndFaces) {
  const auto path = TempPath("vantage_common_ply_ascii.ply");
  WriteText(path,
            "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 4\r\nproperty double x\r\n"
            "property double y\r\nproperty double z\r\nproperty uchar red\r\nproperty float scalar_intensity\r\n"
            "element face 2\r\nproperty list uchar int vertex_indices\r\nproperty uchar flags\r\nend_header\r\n"
            "0 0 0 255 1\n1 0 0 255 2\n1 1 0.5 255 3\n0 1 0.5 255 4\n3 0 1 2 7\n4 0 1 2 3 9\n");
  const PlyData data = ReadPlyData(path.string());
  ASSERT_EQ(data.vertices.size(), 4u);
  EXPECT_EQ(data.vertices.points[2], Eigen::Vector3d(1, 1, 0.5));
  ASSERT_EQ(data.vertices.intensities.size(), 4u);
  EXPECT_EQ(data.vertices.intensities[3], 4.0f);
  ASSERT_EQ(data.faces.size(), 2u);
  EXPECT_EQ(data.faces[0], (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(data.faces[1], (std::vector<std::uint32_t>{0, 1, 2, 3}));
  std::filesystem::remove(path);
}

TEST(Ply, BigEndianBinaryWithAnElementBeforeTheVertices) {
  const auto path = TempPath("vantage_common_ply_big_endian.ply");
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement camera 1\nproperty list uchar short view\nelement vertex 1\n"
      "property float x\nproperty float y\nproperty double z\nend_header\n";
  bytes += std::string("\x02\x00\x01\x00\x02", 5);              // camera: a list of two shorts
  bytes += std::string("\x3f\x80\x00\x00", 4);                  // 1.0f
  bytes += std::string("\xc0\x00\x00\x00", 4);                  // -2.0f
  bytes += std::string("\x40\x08\x00\x00\x00\x00\x00\x00", 8);  // 3.0
  WriteText(path, bytes);
  const PointCloud cloud = ReadPly(path.string());
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3d(1, -2, 3));
  std::filesystem::remove(path);
}

TEST(Ply, BrokenFilesNameTheProblem) {
  const auto path = TempPath("vantage_common_ply_broken.ply");
  PointCloud cloud;
  cloud.points = {{1, 2, 3}, {4, 5, 6}};
  WritePly(path.string(), cloud);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 4);
  EXPECT_NE(ErrorOf(path).find("element 'vertex' declares 2 records, more than the 20 bytes after the header can hold"),
            std::string::npos)
      << ErrorOf(path);

  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n");
  EXPECT_NE(ErrorOf(path).find("header line 4: unknown property type 'quad'"), std::string::npos) << ErrorOf(path);

  WriteText(path,
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
            "end_header\n1 2 3\n4 five 6\n");
  EXPECT_NE(ErrorOf(path).find("element 'vertex' 1 of 2: a value is not a number"), std::string::npos) << ErrorOf(path);

  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n");
  EXPECT_NE(ErrorOf(path).find("lacks x, y or z"), std::string::npos) << ErrorOf(path);

  WriteText(path,
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0 5\n");
  EXPECT_NE(ErrorOf(path).find("vertex index 5 is out of range"), std::string::npos) << ErrorOf(path);

  WriteText(path, "solid cube\n");
  EXPECT_NE(ErrorOf(path).find("not a PLY file"), std::string::npos) << ErrorOf(path);
  std::filesystem::remove(path);
  EXPECT_NE(ErrorOf(path).find("cannot open"), std::string::npos) << ErrorOf(path);
}

void WriteBytes(const std::filesystem::path& path, const std::string& header, const std::vector<float>& body) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << header;
  out.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size() * sizeof(float)));
}

TEST(Ply, CountsTheFileCannotHoldAreRefusedBeforeAnythingIsAllocated) {
  const auto path = TempPath("vantage_common_ply_hostile.ply");
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  // 2^62 records of 12 bytes: the block's size would wrap to 0 in 64 bits, and the reader would walk off it.
  WriteBytes(path, "ply\nformat binary_little_endian 1.0\nelement vertex 4611686018427387904\n" + xyz + "end_header\n",
             {1, 2, 3});
  EXPECT_NE(ErrorOf(path).find("element 'vertex' declares 4611686018427387904 records, more than the 12 bytes"),
            std::string::npos)
      << ErrorOf(path);
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 1000000000000\n" + xyz + "end_header\n1 2 3\n");
  EXPECT_NE(ErrorOf(path).find("element 'vertex' declares 1000000000000 records"), std::string::npos) << ErrorOf(path);
  // Faces count too: one vertex fits, a billion faces after it do not.
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                      "element face 1000000000\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n3 0 0 0\n");
  EXPECT_NE(ErrorOf(path).find("element 'face' declares 1000000000 records"), std::string::npos) << ErrorOf(path);
  // The tightest legal ascii file (no newline at its end) still reads.
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 2\n" + xyz + "end_header\n1 2 3 4 5 6");
  EXPECT_EQ(ReadPlyData(path.string()).vertices.size(), 2u);
  std::filesystem::remove(path);
}

TEST(Ply, ListCountsAndFaceIndexesAreCheckedBeforeTheyAreCast) {
  const auto path = TempPath("vantage_common_ply_lists.ply");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list float float vertex_indices\nend_header\n";
  const std::vector<float> vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  auto with_face = [&](std::vector<float> face) {
    std::vector<float> body = vertices;
    body.insert(body.end(), face.begin(), face.end());
    return body;
  };
  WriteBytes(path, header, with_face({std::nanf(""), 0, 1, 2}));
  EXPECT_NE(ErrorOf(path).find("element 'face' 0 of 1: a list of nan items"), std::string::npos) << ErrorOf(path);
  WriteBytes(path, header, with_face({2.5f, 0, 1, 2}));
  EXPECT_NE(ErrorOf(path).find("a list of 2.500000 items"), std::string::npos) << ErrorOf(path);
  WriteBytes(path, header, with_face({3, 0, -1, 2}));
  EXPECT_NE(ErrorOf(path).find("element 'face' 0: vertex index -1.000000 is not a vertex number"), std::string::npos)
      << ErrorOf(path);
  WriteBytes(path, header, with_face({3, 0, 1e30f, 2}));
  EXPECT_NE(ErrorOf(path).find("is not a vertex number"), std::string::npos) << ErrorOf(path);
  WriteBytes(path, header, with_face({3, 0, 1, 2}));
  const PlyData mesh = ReadPlyData(path.string());
  ASSERT_EQ(mesh.faces.size(), 1u);
  EXPECT_EQ(mesh.faces[0], (std::vector<std::uint32_t>{0, 1, 2}));
  std::filesystem::remove(path);
}

TEST(Ply, ReadsTheKittiPair) {
  const PointCloud cloud = ReadPly("../shared/data/kitti_pair/source.ply");
  EXPECT_EQ(cloud.size(), 69792u);
  EXPECT_EQ(cloud.intensities.size(), cloud.size());
}

}  // namespace
}  // namespace vantage
