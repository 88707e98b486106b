// The survey writers against independent readers from npm (tests/node/read_exports.mjs): LAS by @loaders.gl/las,
// E57 by web-e57 (the Rust e57 crate in WebAssembly, which verifies every page checksum). Ground truth is the
// synthetic input: each point's mission-frame position is the scan pose applied to its scan-frame point.
#include <gtest/gtest.h>

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "mission/export/crc32c.hpp"
#include "mission/export/e57_writer.hpp"
#include "mission/export/las_writer.hpp"

namespace vantage::mission {
namespace {

namespace fs = std::filesystem;

constexpr const char* kReader = "tests/node/read_exports.mjs";
constexpr const char* kNodeModules = "tests/node/node_modules";

// Three scans (and an empty one) with rotations about tilted axes and translations far from the origin (the LAS offset
// matters); the last has more points than one E57 data packet holds, so the reader must join packets.
std::vector<SurveyScan> SyntheticScans() {
  std::mt19937 random(14);
  std::uniform_real_distribution<double> coordinate(-8.0, 8.0);
  std::uniform_real_distribution<float> intensity(0.0F, 1.0F);
  std::uniform_real_distribution<float> temperature(275.0F, 310.0F);
  const std::vector<std::size_t> sizes = {300, 451, 5000};
  const std::vector<Eigen::Vector3d> axes = {{0.2, 0.3, 1.0}, {1.0, -0.4, 0.3}, {-0.3, 0.9, 0.5}};
  const std::vector<double> angles = {0.7, -2.1, 2.9};
  const std::vector<Eigen::Vector3d> translations = {{12.25, -4.5, 1.2}, {-3.0, 7.75, 0.4}, {512.3, 1033.9, -2.6}};
  std::vector<SurveyScan> scans;
  for (std::size_t s = 0; s < sizes.size(); ++s) {
    SurveyScan scan;
    scan.name = "scan " + std::to_string(s + 1) + " <&>";
    scan.pose_in_mission = Eigen::Isometry3d::Identity();
    scan.pose_in_mission.linear() = Eigen::AngleAxisd(angles[s], axes[s].normalized()).toRotationMatrix();
    scan.pose_in_mission.translation() = translations[s];
    for (std::size_t i = 0; i < sizes[s]; ++i) {
      scan.points_in_scan.emplace_back(coordinate(random), coordinate(random), coordinate(random) / 4.0);
      scan.intensities.push_back(intensity(random));
      scan.temperatures_k.push_back(temperature(random));
    }
    scans.push_back(scan);
  }
  SurveyScan empty;  // a scan that returned nothing still has its place, pose and name
  empty.name = "empty scan";
  empty.pose_in_mission.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  scans.insert(scans.begin() + 1, empty);
  return scans;
}

// One folder per suite, so no suite removes another's files whatever order they run in.
fs::path TempDirectory(const std::string& suite) {
  const fs::path directory =
      fs::temp_directory_path() / ("vantage_export_test_" + std::to_string(::getpid()) + "_" + suite);
  fs::create_directories(directory);
  return directory;
}

// Runs the reader; its stdout is one JSON document. Fails (not skips) when the npm packages are absent.
// An empty `las` reads the E57 alone.
nlohmann::json ReadBack(const fs::path& las, const fs::path& e57) {
  if (!fs::exists(kNodeModules)) {
    ADD_FAILURE() << kNodeModules << " is missing: run `make node-deps` (or `cd tests/node && npm ci`) first";
    return {};
  }
  const std::string first = las.empty() ? std::string("--e57-only") : "'" + las.string() + "'";
  const std::string command = std::string("node ") + kReader + " " + first + " '" + e57.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command;
    return {};
  }
  std::string output;
  char buffer[65536];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, count);
  const int status = ::pclose(pipe);
  if (status != 0) {
    ADD_FAILURE() << command << " exited with status " << status;
    return {};
  }
  return nlohmann::json::parse(output);
}

std::vector<std::uint8_t> FileBytes(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

std::vector<Eigen::Vector3d> MissionPoints(const std::vector<SurveyScan>& scans) {
  std::vector<Eigen::Vector3d> points;
  for (const SurveyScan& scan : scans) {
    for (const Eigen::Vector3d& point : scan.points_in_scan) points.push_back(scan.pose_in_mission * point);
  }
  return points;
}

Eigen::Vector3d AsVector(const nlohmann::json& xyz) {
  return {xyz.at(0).get<double>(), xyz.at(1).get<double>(), xyz.at(2).get<double>()};
}

// The files are written and read back once for the suite: the readers are WebAssembly modules Node loads in ~1 s.
// An E57 file's logical bytes (the page checksums taken out), addressed by the physical offsets E57 stores.
class E57LogicalBytes {
 public:
  explicit E57LogicalBytes(const std::vector<std::uint8_t>& file) {
    for (std::size_t page = 0; page + 1024 <= file.size(); page += 1024) {
      bytes_.insert(bytes_.end(), file.begin() + static_cast<std::ptrdiff_t>(page),
                    file.begin() + static_cast<std::ptrdiff_t>(page + 1020));
    }
  }
  template <typename Number>
  Number At(std::uint64_t physical_offset, std::uint64_t logical_delta = 0) const {
    const std::uint64_t logical = physical_offset - physical_offset / 1024 * 4 + logical_delta;
    Number value{};
    if (logical + sizeof(Number) <= bytes_.size()) std::memcpy(&value, &bytes_[logical], sizeof(Number));
    return value;
  }

 private:
  std::vector<std::uint8_t> bytes_;
};

struct IndexChunk {
  std::uint64_t first_record = 0;
  std::uint64_t physical_offset = 0;
};

// The level-0 entries under the index packet at `offset`, in order, descending through higher levels.
void CollectIndex(const E57LogicalBytes& file, std::uint64_t offset, int expected_level, std::vector<IndexChunk>& out) {
  ASSERT_EQ(file.At<std::uint8_t>(offset), 0) << "not an index packet at " << offset;
  ASSERT_EQ(file.At<std::uint8_t>(offset, 6), expected_level);
  const auto entries = file.At<std::uint16_t>(offset, 4);
  ASSERT_GE(entries, 1);
  ASSERT_LE(entries, 2048);
  ASSERT_EQ(file.At<std::uint16_t>(offset, 2) + 1U, 16U + 16U * entries) << "index packet length";
  for (std::uint16_t i = 0; i < entries; ++i) {
    const IndexChunk chunk{file.At<std::uint64_t>(offset, 16 + 16 * i), file.At<std::uint64_t>(offset, 24 + 16 * i)};
    if (expected_level == 0) {
      out.push_back(chunk);
    } else {
      const std::size_t before = out.size();
      CollectIndex(file, chunk.physical_offset, expected_level - 1, out);
      ASSERT_GT(out.size(), before);
      ASSERT_EQ(out[before].first_record, chunk.first_record);
    }
  }
}

class MissionExportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = TempDirectory("read_back");
    scans_ = SyntheticScans();
    WriteLas((directory_ / "mission.las").string(), scans_);
    E57Settings settings;
    settings.file_guid = "mission-14";
    WriteE57((directory_ / "mission.e57").string(), scans_, settings);
    read_ = ReadBack(directory_ / "mission.las", directory_ / "mission.e57");
  }
  static void TearDownTestSuite() { fs::remove_all(directory_); }
  void SetUp() override { ASSERT_FALSE(read_.is_null()) << "the readers gave nothing back"; }

  static inline fs::path directory_;
  static inline std::vector<SurveyScan> scans_;
  static inline nlohmann::json read_;
};

TEST_F(MissionExportTest, LasReadBackByLoadersGlMatchesTheMissionFramePoints) {
  const std::vector<Eigen::Vector3d> expected = MissionPoints(scans_);
  const nlohmann::json& las = read_.at("las");
  ASSERT_EQ(las.at("point_count").get<std::size_t>(), expected.size());
  ASSERT_EQ(las.at("positions").size(), expected.size());
  EXPECT_EQ(las.at("point_format").get<int>(), 6);
  EXPECT_EQ(las.at("version").get<std::string>(), "1.4");
  double worst_m = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    worst_m = std::max(worst_m, (AsVector(las.at("positions").at(i)) - expected[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_m, 0.001) << "worst coordinate error " << worst_m << " m";
  std::printf("LAS: %zu points, worst coordinate error %.6f mm\n", expected.size(), worst_m * 1000.0);

  std::size_t index = 0;
  int worst_intensity_step = 0;
  for (const SurveyScan& scan : scans_) {
    for (float intensity : scan.intensities) {
      const int expected_step = static_cast<int>(std::lround(intensity * 65535.0));
      worst_intensity_step =
          std::max(worst_intensity_step, std::abs(las.at("intensities").at(index++).get<int>() - expected_step));
    }
  }
  EXPECT_LE(worst_intensity_step, 1);

  Eigen::Vector3d min = expected.front();
  Eigen::Vector3d max = expected.front();
  for (const Eigen::Vector3d& point : expected) {
    min = min.cwiseMin(point);
    max = max.cwiseMax(point);
  }
  EXPECT_LT((AsVector(las.at("mins")) - min).cwiseAbs().maxCoeff(), 0.001);
  EXPECT_LT((AsVector(las.at("maxs")) - max).cwiseAbs().maxCoeff(), 0.001);
}

TEST_F(MissionExportTest, LasHeaderHasWktAndTemperatureExtraBytes) {
  // The header fields loaders.gl does not interpret, read here from the bytes against the LAS 1.4 layout.
  const std::vector<std::uint8_t> bytes = FileBytes(directory_ / "mission.las");
  ASSERT_GE(bytes.size(), 375U);
  std::uint16_t global_encoding = 0;
  std::memcpy(&global_encoding, &bytes[6], 2);
  EXPECT_EQ(global_encoding & 0x10, 0x10) << "WKT bit";
  std::uint32_t legacy_count = 1;
  std::memcpy(&legacy_count, &bytes[107], 4);
  EXPECT_EQ(legacy_count, 0U) << "LAS 1.4 wants the legacy count zero for format 6";
  std::uint64_t first_return_count = 0;
  std::memcpy(&first_return_count, &bytes[255], 8);
  EXPECT_EQ(first_return_count, MissionPoints(scans_).size());
  // point_source_id (bytes 20-21 of each 34-byte record) is the scan's position plus one.
  std::uint32_t point_data_offset = 0;
  std::memcpy(&point_data_offset, &bytes[96], 4);
  std::size_t record = 0;
  for (std::size_t s = 0; s < scans_.size(); ++s) {
    for (std::size_t i = 0; i < scans_[s].points_in_scan.size(); ++i, ++record) {
      std::uint16_t source = 0;
      std::memcpy(&source, &bytes[point_data_offset + record * 34 + 20], 2);
      ASSERT_EQ(source, s + 1) << "record " << record;
    }
  }
  EXPECT_EQ(bytes.size(), point_data_offset + record * 34);
  // The extra bytes after the 30 of format 6: each point's temperature, bit for bit.
  record = 0;
  for (const SurveyScan& scan : scans_) {
    for (float temperature_k : scan.temperatures_k) {
      float stored = 0.0F;
      std::memcpy(&stored, &bytes[point_data_offset + record++ * 34 + 30], 4);
      ASSERT_EQ(stored, temperature_k);
    }
  }
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_NE(text.find("LASF_Projection"), std::string::npos);
  EXPECT_NE(text.find("LOCAL_CS[\"Vantage mission frame\""), std::string::npos);
  EXPECT_NE(text.find("LASF_Spec"), std::string::npos);
  EXPECT_NE(text.find("temperature"), std::string::npos);
}

TEST_F(MissionExportTest, E57ReadBackByWebE57HasEveryScanWithItsPoseAndPoints) {
  const nlohmann::json& e57 = read_.at("e57");
  ASSERT_EQ(e57.at("scans").size(), scans_.size());
  for (std::size_t s = 0; s < scans_.size(); ++s) {
    const nlohmann::json& scan = e57.at("scans").at(s);
    EXPECT_EQ(scan.at("name").get<std::string>(), scans_[s].name);
    EXPECT_EQ(scan.at("guid").get<std::string>(), "mission-14/scan/" + std::to_string(s));
    EXPECT_EQ(scan.at("record_count").get<std::size_t>(), scans_[s].points_in_scan.size());
    EXPECT_EQ(scan.at("points_read").get<std::size_t>(), scans_[s].points_in_scan.size());
    const Eigen::Quaterniond expected_rotation(scans_[s].pose_in_mission.linear());
    const nlohmann::json& rotation = scan.at("rotation");
    const Eigen::Quaterniond read_rotation(rotation.at("w").get<double>(), rotation.at("x").get<double>(),
                                           rotation.at("y").get<double>(), rotation.at("z").get<double>());
    // q and -q are the same rotation.
    EXPECT_GT(std::abs(read_rotation.dot(expected_rotation)), 1.0 - 1e-12);
    EXPECT_LT(read_rotation.angularDistance(expected_rotation), 1e-6);
    EXPECT_LT((AsVector(scan.at("translation")) - scans_[s].pose_in_mission.translation()).norm(), 1e-6);
  }

  const std::vector<Eigen::Vector3d> expected = MissionPoints(scans_);
  ASSERT_EQ(e57.at("points").size(), expected.size());
  double worst_m = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    worst_m = std::max(worst_m, (AsVector(e57.at("points").at(i)) - expected[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_m, 0.001) << "worst coordinate error " << worst_m << " m";
  std::printf("E57: %zu scans, %zu points, worst coordinate error %.6f mm\n", scans_.size(), expected.size(),
              worst_m * 1000.0);
  EXPECT_TRUE(e57.at("declares_temperature").get<bool>());

  // Intensity as the reader scales it for its grey output: (i - min) / (max - min) * 255 over each scan's limits,
  // which the writer sets to the scan's own intensity range.
  ASSERT_EQ(e57.at("intensity_grey").size(), expected.size());
  std::size_t index = 0;
  int worst_grey_step = 0;
  for (const SurveyScan& scan : scans_) {
    if (scan.intensities.empty()) continue;
    const auto [min, max] = std::minmax_element(scan.intensities.begin(), scan.intensities.end());
    for (float intensity : scan.intensities) {
      const double grey = (intensity - *min) / (*max - *min) * 255.0;
      worst_grey_step =
          std::max(worst_grey_step,
                   static_cast<int>(std::ceil(std::abs(e57.at("intensity_grey").at(index++).get<double>() - grey))));
    }
  }
  EXPECT_LE(worst_grey_step, 1);
}

TEST_F(MissionExportTest, E57PosesTheReaderAppliedEqualTheScanPoses) {
  // The reader places each scan's points with the pose it parsed; the rigid motion from the written scan-frame points
  // to the points it returned is that pose, recovered without reading the XML text.
  const nlohmann::json& points = read_.at("e57").at("points");
  std::size_t first = 0;
  for (const SurveyScan& scan : scans_) {
    const auto count = static_cast<Eigen::Index>(scan.points_in_scan.size());
    if (count == 0) continue;
    ASSERT_GE(points.size(), first + scan.points_in_scan.size());
    Eigen::Matrix3Xd in_scan(3, count);
    Eigen::Matrix3Xd read(3, count);
    for (Eigen::Index i = 0; i < count; ++i) {
      in_scan.col(i) = scan.points_in_scan[static_cast<std::size_t>(i)];
      read.col(i) = AsVector(points.at(first + static_cast<std::size_t>(i)));
    }
    const Eigen::Matrix4d fitted = Eigen::umeyama(in_scan, read, false);
    EXPECT_LT((fitted.topLeftCorner<3, 3>() - scan.pose_in_mission.linear()).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((fitted.topRightCorner<3, 1>() - scan.pose_in_mission.translation()).cwiseAbs().maxCoeff(), 1e-6);
    first += scan.points_in_scan.size();
  }
}

TEST_F(MissionExportTest, E57EveryPageEndsInItsCrc32c) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  ASSERT_EQ(Crc32c(check, sizeof(check)), 0xE3069283U);  // the CRC-32C check value
  const std::vector<std::uint8_t> bytes = FileBytes(directory_ / "mission.e57");
  ASSERT_EQ(bytes.size() % 1024, 0U);
  ASSERT_GT(bytes.size(), 1024U * 4);
  for (std::size_t page = 0; page < bytes.size() / 1024; ++page) {
    const std::uint8_t* start = &bytes[page * 1024];
    const std::uint32_t stored = (std::uint32_t{start[1020]} << 24) | (std::uint32_t{start[1021]} << 16) |
                                 (std::uint32_t{start[1022]} << 8) | std::uint32_t{start[1023]};
    ASSERT_EQ(Crc32c(start, 1020), stored) << "page " << page;
  }
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 8), "ASTM-E57");
  std::uint64_t physical_length = 0;
  std::memcpy(&physical_length, &bytes[16], 8);
  EXPECT_EQ(physical_length, bytes.size());
}

TEST_F(MissionExportTest, E57WithOneFlippedByteIsRefusedByTheReader) {
  // The reader really checks the pages: one changed data byte and it refuses the file.
  std::vector<std::uint8_t> bytes = FileBytes(directory_ / "mission.e57");
  bytes[2 * 1024 + 100] ^= 0x01;
  const fs::path broken = directory_ / "broken.e57";
  std::ofstream(broken, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const std::string command = std::string("node ") + kReader + " --e57-only '" + broken.string() + "' 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char sink[4096];
  while (std::fread(sink, 1, sizeof(sink), pipe) > 0) {
  }
  EXPECT_NE(::pclose(pipe), 0);
}

TEST(MissionExportE57Index, OneRecordPacketsAreReadAndIndexedOnTwoLevels) {
  // 64-byte packets hold one record each: the 5000-point scan needs 5000 data packets, more than one index packet
  // holds (2048), so a level-1 packet points at three level-0 ones. The reader still reads every point.
  const fs::path directory = TempDirectory("index");
  const std::vector<SurveyScan> scans = SyntheticScans();
  E57Settings settings;
  settings.max_data_packet_bytes = 64;
  WriteE57((directory / "small.e57").string(), scans, settings);
  const nlohmann::json read = ReadBack({}, directory / "small.e57");
  ASSERT_FALSE(read.is_null());
  const std::vector<Eigen::Vector3d> expected = MissionPoints(scans);
  ASSERT_EQ(read.at("e57").at("points").size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_LT((AsVector(read.at("e57").at("points").at(i)) - expected[i]).norm(), 1e-9) << "point " << i;
  }

  const E57LogicalBytes file(FileBytes(directory / "small.e57"));
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const auto section = read.at("e57").at("scans").at(s).at("file_offset").get<std::uint64_t>();
    ASSERT_EQ(file.At<std::uint8_t>(section), 1) << "compressed vector section id";
    const auto data_offset = file.At<std::uint64_t>(section, 16);
    const auto index_offset = file.At<std::uint64_t>(section, 24);
    const std::size_t count = scans[s].points_in_scan.size();
    if (count == 0) {
      EXPECT_EQ(index_offset, 0U);
      continue;
    }
    const int top_level = count > 2048 ? 1 : 0;
    std::vector<IndexChunk> chunks;
    CollectIndex(file, index_offset, top_level, chunks);
    ASSERT_EQ(chunks.size(), count);
    EXPECT_EQ(chunks.front().physical_offset, data_offset);
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      ASSERT_EQ(chunks[i].first_record, i);
      ASSERT_EQ(file.At<std::uint8_t>(chunks[i].physical_offset), 1) << "not a data packet, chunk " << i;
      ASSERT_EQ(file.At<std::uint16_t>(chunks[i].physical_offset, 4), 5) << "bytestreams, chunk " << i;
      // The packet's x bytestream holds this record's x.
      const double x = file.At<double>(chunks[i].physical_offset, 16);
      ASSERT_EQ(x, scans[s].points_in_scan[i].x()) << "chunk " << i;
    }
  }
  fs::remove_all(directory);
}

TEST(MissionExportInput, BadScansThrowAndWriteNothing) {
  const fs::path directory = TempDirectory("input");
  std::vector<SurveyScan> scans = SyntheticScans();
  scans[2].points_in_scan[7].y() = std::nan("");
  EXPECT_THROW(WriteLas((directory / "bad.las").string(), scans), std::invalid_argument);
  EXPECT_THROW(WriteE57((directory / "bad.e57").string(), scans), std::invalid_argument);
  scans = SyntheticScans();
  scans[0].intensities.pop_back();
  EXPECT_THROW(WriteLas((directory / "bad.las").string(), scans), std::invalid_argument);
  scans = SyntheticScans();
  scans[3].pose_in_mission.linear() *= 1.01;
  EXPECT_THROW(WriteE57((directory / "bad.e57").string(), scans), std::invalid_argument);
  EXPECT_THROW(WriteLas((directory / "bad.las").string(), {}), std::invalid_argument);
  scans = SyntheticScans();
  scans[0].name = "scan\x01";
  EXPECT_THROW(WriteE57((directory / "bad.e57").string(), scans), std::invalid_argument);
  scans[0].name = "scan \xff";
  EXPECT_THROW(WriteE57((directory / "bad.e57").string(), scans), std::invalid_argument);
  scans[0].name = "Raum \xc3\xa4";  // UTF-8 is fine
  EXPECT_NO_THROW(WriteE57((directory / "good.e57").string(), scans));
  LasSettings coarse;
  coarse.scale_m = 0.01;  // would lose the millimetre
  EXPECT_THROW(WriteLas((directory / "bad.las").string(), SyntheticScans(), coarse), std::invalid_argument);
  EXPECT_FALSE(fs::exists(directory / "bad.las"));
  EXPECT_FALSE(fs::exists(directory / "bad.e57"));

  // A failed export leaves an earlier file of the same name as it was.
  const fs::path kept = directory / "kept.e57";
  WriteE57(kept.string(), SyntheticScans());
  const std::vector<std::uint8_t> before = FileBytes(kept);
  scans = SyntheticScans();
  scans[3].temperatures_k[10] = -1.0F;
  EXPECT_THROW(WriteE57(kept.string(), scans), std::invalid_argument);
  EXPECT_EQ(FileBytes(kept), before);
  EXPECT_FALSE(fs::exists(directory / "kept.e57.part"));
  fs::remove_all(directory);
}

}  // namespace
}  // namespace vantage::mission
