// planes.json and planes.obj written from a plane model with known geometry (a floor, a wall with a window), read
// back: the JSON with nlohmann, the OBJ by counting its lines and summing its triangles' areas.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "vantage/wire/planes_files.hpp"

namespace vantage {
namespace {

v1::Vector3 Vec(double x, double y, double z) {
  v1::Vector3 vector;
  vector.set_x(x);
  vector.set_y(y);
  vector.set_z(z);
  return vector;
}

// A 4 x 3 m floor at z = 0: two triangles.
v1::Plane Floor() {
  v1::Plane plane;
  plane.set_id(1);
  plane.set_label(v1::PLANE_LABEL_FLOOR);
  plane.set_confidence(0.97);
  *plane.mutable_normal() = Vec(0, 0, 1);
  plane.set_offset_m(0.0);
  *plane.mutable_centroid() = Vec(2, 1.5, 0);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {4, 0}, {4, 3}, {0, 3}}) {
    *plane.add_vertices() = Vec(x, y, 0);
  }
  for (const std::uint32_t index : {0u, 1u, 2u, 0u, 2u, 3u}) plane.add_triangles(index);
  plane.set_area_m2(12.0);
  plane.set_points(4800);
  plane.set_rmse_m(0.0012);
  return plane;
}

// A 4 x 3 m wall in the plane y = 0 facing +Y, with a 1 x 1 m window: the frame around the hole as 8 triangles.
v1::Plane WallWithWindow() {
  v1::Plane plane;
  plane.set_id(2);
  plane.set_label(v1::PLANE_LABEL_WALL);
  plane.set_confidence(0.9);
  *plane.mutable_normal() = Vec(0, 1, 0);
  plane.set_offset_m(0.0);
  *plane.mutable_centroid() = Vec(2.0, 0, 1.5);
  for (const auto& [x, z] : std::vector<std::pair<double, double>>{{0, 0}, {4, 0}, {4, 3}, {0, 3}}) {
    *plane.add_vertices() = Vec(x, 0, z);
  }
  v1::Ring* hole = plane.add_holes();
  for (const auto& [x, z] : std::vector<std::pair<double, double>>{{1, 1}, {1, 2}, {2, 2}, {2, 1}}) {
    *hole->add_vertices() = Vec(x, 0, z);
  }
  // Outline 0..3, hole 4..7 (h0 = 4 at (1,1), h1 = 5 at (1,2), h2 = 6 at (2,2), h3 = 7 at (2,1)).
  for (const std::uint32_t index : {0u, 1u, 7u, 0u, 7u, 4u, 1u, 2u, 6u, 1u, 6u, 7u,  //
                                    2u, 3u, 5u, 2u, 5u, 6u, 3u, 0u, 4u, 3u, 4u, 5u}) {
    plane.add_triangles(index);
  }
  plane.set_area_m2(11.0);
  plane.set_points(4000);
  plane.set_rmse_m(0.002);
  return plane;
}

v1::PlaneModel Model() {
  v1::PlaneModel model;
  model.set_mission_id("m-1");
  model.set_frame("mission");
  *model.add_planes() = Floor();
  *model.add_planes() = WallWithWindow();
  model.add_scan_ids("scan-1");
  model.add_scan_ids("scan-2");
  model.set_updated_at("2026-12-17T19:00:00Z");
  return model;
}

TEST(PlanesFiles, JsonHasTheIssuesSchemaAndReadsBack) {
  const nlohmann::json document = nlohmann::json::parse(PlanesJson(Model()));
  EXPECT_EQ(document.at("frame"), "mission");
  ASSERT_EQ(document.at("planes").size(), 2u);
  const nlohmann::json& floor = document.at("planes")[0];
  for (const char* key : {"id", "label", "confidence", "normal", "offset_m", "centroid", "vertices", "holes", "area_m2",
                          "points", "rmse_m"}) {
    EXPECT_TRUE(floor.contains(key)) << key;
  }
  EXPECT_EQ(floor.at("id"), 1);
  EXPECT_EQ(floor.at("label"), "floor");
  EXPECT_DOUBLE_EQ(floor.at("confidence").get<double>(), 0.97);
  EXPECT_EQ(floor.at("normal").get<std::vector<double>>(), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(floor.at("centroid").get<std::vector<double>>(), (std::vector<double>{2, 1.5, 0}));
  EXPECT_EQ(floor.at("vertices").size(), 4u);
  EXPECT_EQ(floor.at("vertices")[2].get<std::vector<double>>(), (std::vector<double>{4, 3, 0}));
  EXPECT_TRUE(floor.at("holes").is_array() && floor.at("holes").empty());
  EXPECT_EQ(floor.at("points").get<std::uint64_t>(), 4800u);
  EXPECT_DOUBLE_EQ(floor.at("rmse_m").get<double>(), 0.0012);

  const nlohmann::json& wall = document.at("planes")[1];
  EXPECT_EQ(wall.at("label"), "wall");
  ASSERT_EQ(wall.at("holes").size(), 1u);
  ASSERT_EQ(wall.at("holes")[0].size(), 4u);
  EXPECT_EQ(wall.at("holes")[0][1].get<std::vector<double>>(), (std::vector<double>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(wall.at("area_m2").get<double>(), 11.0);
  EXPECT_EQ(wall.at("triangles").size(), 8u);
  EXPECT_EQ(document.at("scan_ids").get<std::vector<std::string>>(), (std::vector<std::string>{"scan-1", "scan-2"}));
}

TEST(PlanesFiles, EmptyModelIsAnEmptyList) {
  const nlohmann::json document = nlohmann::json::parse(PlanesJson(v1::PlaneModel()));
  EXPECT_EQ(document.at("frame"), "mission");
  EXPECT_TRUE(document.at("planes").is_array() && document.at("planes").empty());
  EXPECT_EQ(PlanesObj(v1::PlaneModel()).find("\nf "), std::string::npos);
}

struct ObjCounts {
  std::size_t vertices = 0;
  std::size_t normals = 0;
  std::map<std::string, std::size_t> faces_per_group;
  std::map<std::string, double> area_per_group;
};

// Reads the OBJ the way a viewer would: global 1-based indices, `f v//vn`.
ObjCounts ReadObj(const std::string& obj) {
  ObjCounts counts;
  std::vector<Eigen::Vector3d> vertices;
  std::string group;
  std::istringstream lines(obj);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    if (kind == "v") {
      Eigen::Vector3d vertex;
      fields >> vertex.x() >> vertex.y() >> vertex.z();
      vertices.push_back(vertex);
      ++counts.vertices;
    } else if (kind == "vn") {
      ++counts.normals;
    } else if (kind == "g") {
      fields >> group;
    } else if (kind == "f") {
      std::vector<Eigen::Vector3d> corners;
      for (std::string corner; fields >> corner;) {
        const std::size_t index = std::stoul(corner.substr(0, corner.find('/')));
        EXPECT_GE(index, 1u);
        EXPECT_LE(index, vertices.size()) << "a face refers to a vertex not written before it";
        corners.push_back(vertices.at(index - 1));
      }
      EXPECT_EQ(corners.size(), 3u);
      ++counts.faces_per_group[group];
      counts.area_per_group[group] += 0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).norm();
    }
  }
  return counts;
}

TEST(PlanesFiles, ObjHasOneGroupPerLabelAndTheTrianglesCoverTheArea) {
  v1::PlaneModel model = Model();
  v1::Plane second_wall = WallWithWindow();
  second_wall.set_id(3);
  *model.add_planes() = second_wall;
  const ObjCounts counts = ReadObj(PlanesObj(model));
  EXPECT_EQ(counts.vertices, 4u + 8u + 8u);
  EXPECT_EQ(counts.normals, 3u);
  EXPECT_EQ(counts.faces_per_group.size(), 2u) << "one group each for the walls and the floor";
  EXPECT_EQ(counts.faces_per_group.at("wall"), 16u);
  EXPECT_EQ(counts.faces_per_group.at("floor"), 2u);
  EXPECT_NEAR(counts.area_per_group.at("wall"), 2 * 11.0, 1e-9) << "the window is left open";
  EXPECT_NEAR(counts.area_per_group.at("floor"), 12.0, 1e-9);
}

TEST(PlanesFiles, ObjLeavesOutAPlaneWhoseTrianglesPointPastItsVertices) {
  v1::PlaneModel model = Model();
  model.mutable_planes(0)->set_triangles(2, 99);
  const ObjCounts counts = ReadObj(PlanesObj(model));
  EXPECT_EQ(counts.faces_per_group.count("floor"), 0u);
  EXPECT_EQ(counts.faces_per_group.at("wall"), 8u);
}

}  // namespace
}  // namespace vantage
