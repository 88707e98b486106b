#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "replay/pose_prior.hpp"
#include "replay/replay_drivers.hpp"
#include "support/error_of.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/wire/ply.hpp"

namespace vantage::replay {
namespace {

namespace fs = std::filesystem;

const std::string kKitti = "../shared/data/kitti_pair";
const std::string kBunny = "../shared/data/bunny";

fs::path FreshFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("vantage_replay_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
}

std::string CsvRow(const std::string& scan, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  char row[256];
  std::snprintf(row, sizeof row, "%s,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f\n", scan.c_str(), t.x(), t.y(), t.z(),
                q.w(), q.x(), q.y(), q.z());
  return row;
}

TEST(Replay, KittiPairWithPriorsFromACsv) {
  // The target scan first (it fixes the map frame), then the source scan with a prior 0.3 m and 2° off the truth.
  const Eigen::Isometry3d target_from_source = ReadPoseFile(kKitti + "/T_target_source.txt");
  const Eigen::Isometry3d offset =
      Eigen::Translation3d(0.2, -0.2, 0.1) * Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d source_prior = offset * target_from_source;
  const fs::path folder = FreshFolder("kitti_csv");
  WriteText(folder / "priors.csv", "scan,x,y,z,qw,qx,qy,qz\n" + CsvRow("target", Eigen::Isometry3d::Identity()) +
                                       CsvRow("source.ply", source_prior));

  ReplaySettings settings;
  settings.folder = kKitti;
  settings.poses_csv = (folder / "priors.csv").string();
  settings.scanner_height_m = 1.73;  // KITTI's lidar height; any value round-trips
  ReplaySession session(settings);
  ReplayScanner scanner(session);
  ReplayBase base(session);
  ASSERT_EQ(session.entries().size(), 2u);
  EXPECT_EQ(session.entries()[0].name, "target.ply");

  EXPECT_TRUE(base.Drive({}).reached);  // nothing scanned yet: the base stays at the first position
  EXPECT_LT((drivers::ScannerPoseOnBase(base.OdometryPose(), 1.73).matrix() - Eigen::Matrix4d::Identity()).norm(),
            1e-9);
  const drivers::Scan target = scanner.Capture({});
  EXPECT_FALSE(target.true_pose_world.has_value());
  EXPECT_EQ(target.points.size(), ReadPly(kKitti + "/target.ply").size());

  const drivers::DriveResult drive = base.Drive({{5.0, 5.0, 0.0}});  // the path given does not matter
  EXPECT_TRUE(drive.reached);
  EXPECT_NEAR(drive.distance_m, source_prior.translation().head<2>().norm(), 1e-6);
  const Eigen::Isometry3d scanner_prior = drivers::ScannerPoseOnBase(base.OdometryPose(), 1.73);
  EXPECT_LT(TranslationDistance(scanner_prior, source_prior), 1e-6);
  EXPECT_LT(RotationAngleDeg(scanner_prior, source_prior), 1e-4);
  const drivers::Scan source = scanner.Capture({});
  ASSERT_EQ(source.points.size(), 69792u);
  ASSERT_EQ(source.points.intensities.size(), source.points.size());

  // Point for point what the file holds, in the file's order.
  const PointCloud file = ReadPly(kKitti + "/source.ply");
  EXPECT_EQ(source.points.points, file.points);
  EXPECT_EQ(source.points.intensities, file.intensities);

  EXPECT_FALSE(base.Drive({}).reached);  // past the last recorded position
  EXPECT_TRUE(session.finished());
  EXPECT_THROW(scanner.Capture({}), std::out_of_range);
  fs::remove_all(folder);
}

TEST(Replay, BunnyFolderWithPoseFilesAndTruth) {
  const fs::path folder = FreshFolder("bunny");
  fs::copy_file(kBunny + "/bun0.pcd", folder / "bun10.pcd");
  fs::copy_file(kBunny + "/bun4.pcd", folder / "bun4.pcd");
  WriteText(folder / "bun4.pose", "0 0 1.4 1 0 0 0\n");
  WriteText(folder / "bun10.pose", "1 0 0\n0 0 90\n");
  WriteText(folder / "bun10.truth", "1.05 0 0 0 0 90\n");
  WriteText(folder / "notes.txt", "not a scan\n");

  ReplaySession session({folder.string(), "", 1.4});
  ASSERT_EQ(session.entries().size(), 2u);
  EXPECT_EQ(session.entries()[0].name, "bun4.pcd");  // natural order: 4 before 10
  ReplayScanner scanner(session);
  ReplayBase base(session);
  EXPECT_LT(base.OdometryPose().translation().norm(), 1e-12);  // scanner at 1.4 m: the base at the origin
  EXPECT_EQ(scanner.Capture({}).points.size(), 361u);
  base.Drive({});
  const drivers::Scan second = scanner.Capture({});
  EXPECT_EQ(second.points.size(), 397u);
  ASSERT_TRUE(second.true_pose_world.has_value());
  EXPECT_NEAR(second.true_pose_world->translation().x(), 1.05, 1e-12);
  EXPECT_NEAR(YawOf(base.OdometryPose()) * 180.0 / M_PI, 90.0, 1e-9);
  fs::remove_all(folder);
}

using testing::ErrorOf;

TEST(Replay, BadFoldersAndFilesNameTheProblem) {
  EXPECT_NE(ErrorOf([] { ReplaySession({"/nonexistent/scans", "", 1.4}); }).find("not a folder"), std::string::npos);
  const fs::path folder = FreshFolder("bad");
  EXPECT_NE(ErrorOf([&] { ReplaySession({folder.string(), "", 1.4}); }).find("no scans"), std::string::npos);
  WriteText(folder / "scan1.xyz", "1 2 3\n");
  WriteText(folder / "scan2.xyz", "1 2 3\n4 5\n");
  WriteText(folder / "scan1.pose", "0 0 0\n");
  EXPECT_NE(ErrorOf([&] {
              ReplaySession({folder.string(), "", 1.4});
            }).find("scan scan2.xyz has no pose prior (scan2.pose or a poses.csv)"),
            std::string::npos);
  WriteText(folder / "scan2.pose", "0 0\n");
  EXPECT_NE(ErrorOf([&] {
              ReplaySession({folder.string(), "", 1.4});
            }).find("scan2.pose: a pose has"),
            std::string::npos);
  WriteText(folder / "scan2.pose", "1 0 0\n");
  ReplaySession session({folder.string(), "", 1.4});
  ReplayScanner scanner(session);
  ReplayBase base(session);
  scanner.Capture({});
  base.Drive({});
  // A bad scan file is found when it is captured, and named.
  EXPECT_NE(ErrorOf([&] { scanner.Capture({}); }).find("scan2.xyz: line 2: expected x y z"), std::string::npos);
  WriteText(folder / "poses.csv", "scan,x,y,yaw_deg\nscan3,0,0,0\n");
  EXPECT_NE(ErrorOf([&] {
              ReplaySession({folder.string(), "", 1.4});
            }).find("scan 'scan3' has no scan file"),
            std::string::npos);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace vantage::replay
