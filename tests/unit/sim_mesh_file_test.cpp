#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "sim/mesh_io/mesh_file.hpp"
#include "sim/worlds/mesh_world.hpp"
#include "sim/worlds/world.hpp"
#include "support/mesh_areas.hpp"

namespace vantage::sim {
namespace {

namespace fs = std::filesystem;

class MeshFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vantage_mesh_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name), std::ios::binary) << text;
    return Path(name);
  }
  fs::path dir_;
};

using testing::AreaByClass;

// The error a call throws, or "" when it does not.
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const MeshFileError& error) {
    return error.what();
  }
  return "";
}

template <typename T>
void Put(std::string& bytes, T value, bool big_endian) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(raw, raw + sizeof(T));
  bytes.append(raw, sizeof(T));
}

std::string PlyOf(const TriangleMesh& mesh, const std::string& format) {
  std::string out = "ply\nformat " + format + " 1.0\ncomment written by a test\nelement vertex " +
                    std::to_string(mesh.vertices.size()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nelement face " +
                    std::to_string(mesh.triangle_count()) +
                    "\nproperty list uchar int vertex_indices\nproperty float quality\nend_header\n";
  const bool big = format == "binary_big_endian";
  for (const auto& v : mesh.vertices) {
    if (format == "ascii") {
      out += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + " 7\n";
    } else {
      for (int k = 0; k < 3; ++k) Put(out, v[k], big);
      Put(out, std::uint8_t{7}, big);
    }
  }
  for (const auto& t : mesh.triangles) {
    if (format == "ascii") {
      out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " 0.5\n";
    } else {
      Put(out, std::uint8_t{3}, big);
      for (int k = 0; k < 3; ++k) Put(out, static_cast<std::int32_t>(t[k]), big);
      Put(out, 0.5f, big);
    }
  }
  return out;
}

TEST_F(MeshFileTest, ObjRoundTripKeepsClassesAndGivesTheSameFreeFloor) {
  const World lab = MakeWorld("lab", 1);
  WriteObj(Path("lab.obj"), lab.mesh);
  const World loaded = MakeWorld(Path("lab.obj"), 1);
  EXPECT_EQ(loaded.mesh.triangle_count(), lab.mesh.triangle_count());
  const auto expected = AreaByClass(lab.mesh), got = AreaByClass(loaded.mesh);
  for (const auto& [surface_class, area] : expected) EXPECT_NEAR(got.at(surface_class), area, 1e-6);
  // Free floor found by casting rays matches the generator's own, but for cells cut by an edge.
  const double lab_free = static_cast<double>(lab.floor.FreeCount()),
               loaded_free = static_cast<double>(loaded.floor.FreeCount());
  EXPECT_NEAR(loaded_free, lab_free, 0.01 * lab_free);
  EXPECT_TRUE(FootprintFree(loaded, loaded.default_start.x, loaded.default_start.y, 0.0));
  EXPECT_TRUE(FootprintFree(loaded, loaded.default_start.x, loaded.default_start.y, 1.0));
}

TEST_F(MeshFileTest, ObjFacesGroupsMaterialsAndIndexForms) {
  const std::string path =
      Write("room.obj",
            "# a floor quad and a wall\r\nv 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nv 0 0 2.5\nv 4 0 2.5\n"
            "g Slab\nusemtl Concrete_Floor\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"
            "o Wall.001\nusemtl Plaster\nf -6//1 -1//1 -5//1\n");
  const NamedMesh mesh = ReadMeshFile(path);
  ASSERT_EQ(mesh.mesh.triangle_count(), 3u);
  EXPECT_EQ(mesh.mesh.triangles[2], (std::array<std::uint32_t, 3>{0, 5, 1}));
  const World world = MeshWorld("room", mesh, {});
  EXPECT_EQ(world.mesh.classes[0], SurfaceClass::kFloor);  // material keyword
  EXPECT_EQ(world.mesh.classes[2], SurfaceClass::kWall);   // group keyword
}

TEST_F(MeshFileTest, AssimpScenesGiveNodesAsGroupsAndMaterials) {
  // An OBJ read through Assimp stands for the formats only Assimp reads (IFC, glTF, ...): the same classification.
  const std::string path = Write("room.obj",
                                 "mtllib room.mtl\nv 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nv 0 0 2.5\nv 4 0 2.5\n"
                                 "g Slab\nusemtl Concrete_Floor\nf 1 2 3 4\ng Wall.001\nusemtl Plaster\nf 1 6 2\n");
  Write("room.mtl", "newmtl Concrete_Floor\nKd 0.5 0.5 0.5\nnewmtl Plaster\nKd 0.9 0.9 0.9\n");
  const NamedMesh mesh = ReadWithAssimp(path);
  ASSERT_EQ(mesh.mesh.triangle_count(), 3u);
  const World world = MeshWorld("room", mesh, {});
  const auto area = AreaByClass(world.mesh);
  EXPECT_NEAR(area.at(SurfaceClass::kFloor), 12.0, 1e-9);  // material keyword
  EXPECT_NEAR(area.at(SurfaceClass::kWall), 5.0, 1e-9);    // group keyword
}

TEST_F(MeshFileTest, PlyAsciiAndBinaryAgree) {
  const World narrow = MakeWorld("narrow", 1);
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    const NamedMesh mesh = ReadMeshFile(Write("narrow.ply", PlyOf(narrow.mesh, format)));
    ASSERT_EQ(mesh.mesh.triangles, narrow.mesh.triangles) << format;
    for (std::size_t i = 0; i < mesh.mesh.vertices.size(); ++i) {
      EXPECT_NEAR((mesh.mesh.vertices[i] - narrow.mesh.vertices[i]).norm(), 0.0, 1e-5) << format;
    }
    // No names: horizontal faces low down are floor, high up ceiling, the rest walls.
    const World world = MeshWorld("narrow", mesh, {});
    const auto area = AreaByClass(world.mesh);
    EXPECT_NEAR(area.at(SurfaceClass::kFloor), 9.16, 1e-3) << format;
    EXPECT_TRUE(world.floor.IsFree(1.5, 1.5));
  }
}

TEST_F(MeshFileTest, StlAsciiSolidsAndBinary) {
  const std::string ascii =
      Write("two.stl",
            "solid floor_slab\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 2 0 0\n"
            "   vertex 2 2 0\n  endloop\n endfacet\nendsolid floor_slab\n"
            "solid Table top\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0.7\n   vertex 1 0 0.7\n"
            "   vertex 1 1 0.7\n  endloop\n endfacet\nendsolid\n");
  const World world = MeshWorld("two", ReadMeshFile(ascii), {});
  ASSERT_EQ(world.mesh.triangle_count(), 2u);
  EXPECT_EQ(world.mesh.classes[0], SurfaceClass::kFloor);
  EXPECT_EQ(world.mesh.classes[1], SurfaceClass::kFurniture);

  // Binary, with a header that starts with "solid" as some exporters write.
  std::string binary = "solid but binary";
  binary.resize(80, ' ');
  Put(binary, std::uint32_t{1}, false);
  for (float value : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 3.f, 0.f, 0.f, 0.f, 3.f, 0.f}) Put(binary, value, false);
  binary.append(2, '\0');
  const NamedMesh mesh = ReadMeshFile(Write("one.STL", binary));
  ASSERT_EQ(mesh.mesh.triangle_count(), 1u);
  EXPECT_NEAR(TriangleArea(mesh.mesh, 0), 4.5, 1e-9);
}

TEST_F(MeshFileTest, SideFileMapsNamesScalesAndTurnsYUp) {
  const std::string path = Write("model.obj",
                                 "v 0 0 0\nv 4000 0 0\nv 4000 0 -4000\nv 0 2000 0\ng Basic Wall 200mm\nf 1 2 3\n"
                                 "g Glazing\nf 1 2 4\n");
  Write(
      "model.obj.json",
      R"({"classes": {"Basic Wall 200mm": "floor"}, "temperatures_k": {"Glazing": 280.5}, "default_temperature_k": 290,
            "up_axis": "y", "scale": 0.001})");
  const World world = LoadMeshWorld(path);
  EXPECT_EQ(world.mesh.classes[0], SurfaceClass::kFloor);   // the map wins over the "wall" keyword
  EXPECT_EQ(world.mesh.classes[1], SurfaceClass::kWindow);  // keyword
  EXPECT_FLOAT_EQ(world.thermal.base_k[0], 290.0f);
  EXPECT_FLOAT_EQ(world.thermal.base_k[1], 280.5f);
  EXPECT_NEAR(world.mesh.vertices[2].y(), 4.0, 1e-12);  // (4000, 0, -4000) mm, y up → (4, 4, 0) m
  EXPECT_NEAR(world.mesh.vertices[3].z(), 2.0, 1e-12);
}

TEST_F(MeshFileTest, BrokenFilesNameTheFileAndLineOrElement) {
  auto error_of = [&](const std::string& name, const std::string& text) {
    const std::string path = Write(name, text);
    return ErrorOf([&] { ReadMeshFile(path); });
  };
  EXPECT_NE(error_of("a.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n").find("a.obj:3: vertex index 3 out of range"),
            std::string::npos);
  EXPECT_NE(error_of("b.obj", "v 0 0 zero\n").find("b.obj:1: 'zero' is not a number"), std::string::npos);
  EXPECT_NE(error_of("c.obj", "v 0 0 0\n").find("c.obj: no faces"), std::string::npos);
  EXPECT_NE(error_of("d.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\n")
                .find("d.ply: header line 4: unknown property type 'flaot'"),
            std::string::npos);
  EXPECT_NE(
      error_of("e.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
          .find("e.ply: element 'face' 0: vertex index 7 is out of range (3 vertices)"),
      std::string::npos);
  World narrow = MakeWorld("narrow", 1);
  std::string truncated = PlyOf(narrow.mesh, "binary_little_endian");
  truncated.resize(truncated.size() - 30);
  EXPECT_NE(error_of("f.ply", truncated)
                .find("f.ply: element 'face' " + std::to_string(narrow.mesh.triangle_count() - 2) + " of " +
                      std::to_string(narrow.mesh.triangle_count()) + ": the file is truncated"),
            std::string::npos);
  EXPECT_NE(error_of("g.ply", "plx\n").find("g.ply: not a PLY file"), std::string::npos);
  EXPECT_NE(
      error_of(
          "i.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n")
          .find("i.ply: element 'face' 1: a face needs at least three vertices"),
      std::string::npos);
  EXPECT_NE(
      error_of("h.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n  endloop\n")
          .find("h.stl:6: a facet has 2 vertices, not 3"),
      std::string::npos);
  std::string short_binary(80, 'x');
  Put(short_binary, std::uint32_t{5}, false);
  EXPECT_NE(error_of("i.stl", short_binary).find("i.stl: binary STL of 84 bytes cannot hold the 5 triangles"),
            std::string::npos);
  // Assimp's formats: its own message, after the file's name.
  const std::string collada_error = error_of("j.dae", "<collada/>");
  EXPECT_EQ(collada_error.rfind(Path("j.dae") + ": ", 0), 0u) << collada_error;
  EXPECT_GT(collada_error.size(), Path("j.dae").size() + 2) << collada_error;
  EXPECT_NE(error_of("j.docx", "text").find("j.docx: unknown mesh format '.docx'"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadMeshFile(Path("missing.ifc")); }).find("missing.ifc: cannot open"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadMeshFile(Path("missing.obj")); }).find("missing.obj: cannot open"), std::string::npos);

  Write("k.json", R"({"classes": {"Wall": "wal"}})");
  EXPECT_NE(
      ErrorOf([&] { ReadMeshClassMap(Path("k.json")); }).find("k.json: classes.Wall: 'wal' is not a surface class"),
      std::string::npos);
  Write("l.json", R"({"classes": )");
  EXPECT_NE(ErrorOf([&] { ReadMeshClassMap(Path("l.json")); }).find("l.json: "), std::string::npos);
  // Numbers out of range: a temperature no building surface has, a scale that makes the model's coordinates infinite.
  Write("m.json", R"({"temperatures_k": {"Glazing": -5}})");
  EXPECT_NE(ErrorOf([&] { ReadMeshClassMap(Path("m.json")); }).find("m.json: temperatures_k.Glazing: -5"),
            std::string::npos);
  Write("n.json", R"({"default_temperature_k": 1e300})");
  EXPECT_NE(ErrorOf([&] { ReadMeshClassMap(Path("n.json")); }).find("n.json: default_temperature_k: "),
            std::string::npos);
  Write("o.json", R"({"scale": 1e308})");
  EXPECT_NE(ErrorOf([&] { ReadMeshClassMap(Path("o.json")); }).find("o.json: scale must be in [1e-6, 1e3]"),
            std::string::npos);
  EXPECT_THROW(MakeWorld(Path("missing.stl"), 1), MeshFileError);
}

}  // namespace
}  // namespace vantage::sim
