#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vantage/geometry/kdtree.hpp"
#include "vantage/registration/normals.hpp"

namespace vantage::registration {

enum class IcpMetric { kPointToPlane, kPointToPoint };

// One stage of the schedule: a correspondence radius, its iteration limit and the source sampling it runs on.
struct IcpStage {
  double radius_m = 0.0;
  int max_iterations = 0;
  double source_voxel_m = 0.0;  // 0: the source as given
};

// BIMBot Algorithm 1: ICP five times with a shrinking correspondence radius, each stage seeded by the previous.
struct IcpSettings {
  // The paper's radii [0.3, 0.1, 0.05, 0.02, 0.01] m and iterations [80, 50, 40, 40, 30]. Source voxel per stage:
  // coarse stages need few points to find the basin, fine ones enough to average the noise. 5 cm at the fine stages
  // leaves ≈ 10⁵ points of a room scan, which pin the pose to hundredths of a millimetre in the simulated lab (2 cm
  // sampling measured no better, at 3× the ICP time).
  std::vector<IcpStage> stages = {
      {.radius_m = 0.3, .max_iterations = 80, .source_voxel_m = 0.10},
      {.radius_m = 0.1, .max_iterations = 50, .source_voxel_m = 0.06},
      {.radius_m = 0.05, .max_iterations = 40, .source_voxel_m = 0.05},
      {.radius_m = 0.02, .max_iterations = 40, .source_voxel_m = 0.05},
      {.radius_m = 0.01, .max_iterations = 30, .source_voxel_m = 0.05},
  };
  // Vantage's addition before the paper's schedule: an odometry error of 40 cm and 5° leaves points up to ≈ 0.8 m from
  // their surface at 5 m range, beyond the first radius, and the 0.3 m stage then locks onto the wrong wall. Wide,
  // sparse stages pull the scan into the basin first; they cost little (a few thousand points).
  std::vector<IcpStage> capture_stages = {
      {.radius_m = 1.0, .max_iterations = 30, .source_voxel_m = 0.25},
      {.radius_m = 0.6, .max_iterations = 30, .source_voxel_m = 0.15},
  };
  IcpMetric metric = IcpMetric::kPointToPlane;
  // Geman–McClure scale as a share of the stage radius: residuals well inside the radius keep full weight.
  double kernel_scale_of_radius = 1.0 / 3.0;
  // A stage ends when one update moves less than this.
  double converged_translation_m = 1e-5;
  double converged_rotation_rad = 1e-6;
  std::size_t min_correspondences = 30;

  // Empty when every field is within its range; else which field is not, with its value, range and unit. At least
  // one (paper) stage: the quality figures are taken at the last one's radius and sampling.
  std::optional<std::string> Validate() const;
};

// The whole schedule: capture stages first, then the paper's.
std::vector<IcpStage> StagesOf(const IcpSettings& settings);

// The map side of a registration: points, normals and the kd-tree, built once and shared by all stages (and by the
// quality figures). `point_spacing_m` is the map's voxel size: the nearest map sample of a surface point can lie that
// far along the surface, so the correspondence search looks that much beyond the stage radius.
class IcpTarget {
 public:
  // Empty `normals`: estimated here by PCA (unoriented). `normals_face_scanners`: each normal points toward the
  // scanner that saw its point (a combined map's crop), so matches against the back of a surface are rejected.
  IcpTarget(std::vector<Eigen::Vector3d> points, std::vector<Eigen::Vector3d> normals, double point_spacing_m,
            const NormalSettings& normal_settings = {}, bool normals_face_scanners = false);
  // The kd-tree refers to `points_` where it is: the target must not move.
  IcpTarget(IcpTarget&&) = delete;
  IcpTarget& operator=(IcpTarget&&) = delete;

  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  const std::vector<Eigen::Vector3d>& normals() const { return normals_; }
  const PointKdTree& tree() const { return *tree_; }
  double point_spacing_m() const { return point_spacing_m_; }
  bool normals_face_scanners() const { return normals_face_scanners_; }
  // Whether a point placed at `placed` by a scanner at `scanner_origin` may match target point `index`.
  bool Compatible(std::uint32_t index, const Eigen::Vector3d& placed, const Eigen::Vector3d& scanner_origin) const {
    return !normals_face_scanners_ || SeesFrontSide(normals_[index], placed, scanner_origin);
  }
  bool empty() const { return points_.empty(); }

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<Eigen::Vector3d> normals_;
  std::unique_ptr<PointKdTree> tree_;
  double point_spacing_m_;
  bool normals_face_scanners_;
};

// The pose update of a Gauss–Newton step `delta` = [rotation vector, translation], applied on the left
// (update * pose): a rotation about the origin, then the translation. ICP and the pose graph share it, so an ICP
// Hessian is an information matrix for exactly this perturbation.
Eigen::Isometry3d ExpUpdate(const Eigen::Matrix<double, 6, 1>& delta);

// Gauss–Newton normal equations of one ICP iteration, in the left-perturbation [rotation, translation] order.
struct NormalEquations {
  Eigen::Matrix<double, 6, 6> hessian = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> gradient = Eigen::Matrix<double, 6, 1>::Zero();
  double weighted_squared_residuals = 0.0;
  double weight_sum = 0.0;
  std::size_t correspondences = 0;

  NormalEquations& operator+=(const NormalEquations& other);
};

// One linearization of `source` (scanner frame) placed at `pose` against the target, within `radius_m`. The serial
// loop is the reference; the parallel one (TBB) is what registration uses, and a test checks they agree.
NormalEquations LinearizeSerial(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                                const Eigen::Isometry3d& pose, double radius_m, const IcpSettings& settings);
NormalEquations LinearizeParallel(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                                  const Eigen::Isometry3d& pose, double radius_m, const IcpSettings& settings);

struct IcpStageReport {
  double radius_m = 0.0;
  int iterations = 0;
  std::size_t source_points = 0;
  std::size_t correspondences = 0;
  bool converged = false;
};

struct IcpResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // maps source points into the target frame
  int iterations = 0;
  std::vector<IcpStageReport> stages;
  bool ok = true;  // false when a stage ran out of correspondences (the pose is then the last good one)
};

// One ICP stage at a fixed radius.
IcpStageReport AlignStage(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target, double radius_m,
                          int max_iterations, const IcpSettings& settings, Eigen::Isometry3d& pose);

// All stages of `settings`, from `initial`; `source` is in its own (scanner) frame.
IcpResult AlignCoarseToFine(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                            const Eigen::Isometry3d& initial, const IcpSettings& settings = {});

}  // namespace vantage::registration
