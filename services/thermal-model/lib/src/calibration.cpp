#include "vantage/thermal_model/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "calibration_refinement.hpp"
#include "vantage/geometry/settings_check.hpp"

namespace vantage::thermal_model {
namespace {

using Matrix34 = Eigen::Matrix<double, 3, 4>;

std::string Describe(const char* reason, double value, double limit) {
  std::ostringstream text;
  text << "calibration: " << reason << " (" << value << " against a limit of " << limit << ")";
  return text.str();
}

// The targets' layout (MoPATD places them at several depths): collinear or coplanar targets leave M undetermined.
void CheckLayout(const std::vector<Correspondence>& correspondences, const CalibrationSettings& settings) {
  if (static_cast<int>(correspondences.size()) < settings.min_correspondences) {
    std::ostringstream text;
    text << "calibration: too few correspondences (" << correspondences.size() << "; at least "
         << settings.min_correspondences << " are needed for the 11 unknowns of M)";
    throw CalibrationError(text.str());
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Correspondence& c : correspondences) mean += c.head_m;
  mean /= static_cast<double>(correspondences.size());
  Eigen::MatrixXd centred(correspondences.size(), 3);
  for (std::size_t i = 0; i < correspondences.size(); ++i)
    centred.row(static_cast<Eigen::Index>(i)) = (correspondences[i].head_m - mean).transpose();
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  if (!(spread(0) > 0)) throw CalibrationError("calibration: collinear targets (all at one point)");
  if (spread(1) / spread(0) < settings.min_off_line_ratio)
    throw CalibrationError(Describe("collinear targets: they lie (nearly) on one line; spread off the line",
                                    spread(1) / spread(0), settings.min_off_line_ratio));
  if (spread(2) / spread(0) < settings.min_off_plane_ratio)
    throw CalibrationError(
        Describe("coplanar targets: they lie (nearly) on one plane, place some at other depths; spread off the plane",
                 spread(2) / spread(0), settings.min_off_plane_ratio));
}

// Hartley's normalisation: centred on the origin, scaled to a mean distance of √dimension.
template <int kDim>
Eigen::Matrix<double, kDim + 1, kDim + 1> Normalisation(const std::vector<Eigen::Matrix<double, kDim, 1>>& points) {
  Eigen::Matrix<double, kDim, 1> mean = Eigen::Matrix<double, kDim, 1>::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double distance = 0;
  for (const auto& p : points) distance += (p - mean).norm();
  distance /= static_cast<double>(points.size());
  const double scale = distance > 0 ? std::sqrt(static_cast<double>(kDim)) / distance : 1.0;
  Eigen::Matrix<double, kDim + 1, kDim + 1> transform = Eigen::Matrix<double, kDim + 1, kDim + 1>::Identity();
  transform.template topLeftCorner<kDim, kDim>() *= scale;
  transform.template topRightCorner<kDim, 1>() = -scale * mean;
  return transform;
}

Matrix34 NormalizedDlt(const std::vector<Correspondence>& correspondences, const CalibrationSettings& settings) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  for (const Correspondence& c : correspondences) {
    points.push_back(c.head_m);
    pixels.push_back(c.pixel_px);
  }
  const Eigen::Matrix4d point_transform = Normalisation<3>(points);
  const Eigen::Matrix3d pixel_transform = Normalisation<2>(pixels);
  const auto n = static_cast<Eigen::Index>(correspondences.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(2 * n, 12);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector4d x = point_transform * points[static_cast<std::size_t>(i)].homogeneous();
    const Eigen::Vector3d p = pixel_transform * pixels[static_cast<std::size_t>(i)].homogeneous();
    const double u = p.x() / p.z(), v = p.y() / p.z();
    system.block<1, 4>(2 * i, 4) = -x.transpose();
    system.block<1, 4>(2 * i, 8) = v * x.transpose();
    system.block<1, 4>(2 * i + 1, 0) = x.transpose();
    system.block<1, 4>(2 * i + 1, 8) = -u * x.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(system, Eigen::ComputeFullV);
  const Eigen::VectorXd& values = svd.singularValues();
  // The 12th singular value is the noise; the 11th must stand clear of it, else a second solution (points on a
  // plane and a line through the camera centre, a twisted cubic) makes M ambiguous.
  const double condition = values(10) > 0 ? values(0) / values(10) : std::numeric_limits<double>::infinity();
  if (!(condition <= settings.max_condition_number))
    throw CalibrationError(Describe(
        "poorly conditioned system: the layout does not fix M (e.g. targets on a plane plus a line through the "
        "camera); condition number",
        condition, settings.max_condition_number));
  const Eigen::VectorXd m = svd.matrixV().col(11);
  Matrix34 normalized;
  normalized << m.segment<4>(0).transpose(), m.segment<4>(4).transpose(), m.segment<4>(8).transpose();
  return pixel_transform.inverse() * normalized * point_transform;
}

}  // namespace

std::optional<std::string> CalibrationSettings::Validate() const {
  SettingsCheck check;
  check.Count("min_correspondences", static_cast<std::uint64_t>(std::max(min_correspondences, 0)), 6, 100'000, "pairs")
      .Range("min_off_plane_ratio", min_off_plane_ratio, 0.0, 1.0, "")
      .Range("min_off_line_ratio", min_off_line_ratio, 0.0, 1.0, "")
      .Above("max_condition_number", max_condition_number, 1.0, 1e16, "")
      .Count("refinement_iterations", static_cast<std::uint64_t>(std::max(refinement_iterations, 0)), 0, 10'000,
             "iterations")
      .Range("refinement_tolerance_px", refinement_tolerance_px, 0.0, 1.0, "px");
  return check.error();
}

Matrix34 NormalizeProjection(const Matrix34& projection) {
  const double norm = projection.block<1, 3>(2, 0).norm();
  Matrix34 scaled = projection / norm;
  if (scaled.leftCols<3>().determinant() < 0) scaled = -scaled;
  return scaled;
}

Projected Project(const Matrix34& projection, const Eigen::Vector3d& head_m) {
  const Eigen::Vector3d image = projection * head_m.homogeneous();
  return {image.head<2>() / image.z(), image.z()};
}

ReprojectionError MeasureReprojection(const Matrix34& projection, const std::vector<Correspondence>& correspondences) {
  ReprojectionError error;
  if (correspondences.empty()) return error;
  double sum_squared = 0;
  for (const Correspondence& c : correspondences) {
    const double distance = (Project(projection, c.head_m).pixel_px - c.pixel_px).norm();
    sum_squared += distance * distance;
    error.max_px = std::max(error.max_px, distance);
  }
  error.rms_px = std::sqrt(sum_squared / static_cast<double>(correspondences.size()));
  return error;
}

CameraDecomposition Decompose(const Matrix34& projection) {
  const Matrix34 m = NormalizeProjection(projection);
  const Eigen::Matrix3d left = m.leftCols<3>();
  // RQ through QR of the row-reversed transpose.
  Eigen::Matrix3d flip = Eigen::Matrix3d::Zero();
  flip(0, 2) = flip(1, 1) = flip(2, 0) = 1;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr((flip * left).transpose());
  const Eigen::Matrix3d q = qr.householderQ();
  const Eigen::Matrix3d r = qr.matrixQR().triangularView<Eigen::Upper>();
  Eigen::Matrix3d intrinsics = flip * r.transpose() * flip;
  Eigen::Matrix3d rotation = flip * q.transpose();
  for (int i = 0; i < 3; ++i) {
    if (intrinsics(i, i) < 0) {
      intrinsics.col(i) = -intrinsics.col(i);
      rotation.row(i) = -rotation.row(i);
    }
  }
  CameraDecomposition decomposition;
  decomposition.intrinsics = intrinsics / intrinsics(2, 2);
  decomposition.camera_from_head = rotation;
  decomposition.centre_in_head_m = -left.inverse() * m.col(3);
  return decomposition;
}

CameraCalibration Calibrate(const std::vector<Correspondence>& correspondences, int width_px, int height_px,
                            const CalibrationSettings& settings) {
  if (const auto error = settings.Validate()) throw std::invalid_argument("calibration settings: " + *error);
  if (width_px <= 0 || height_px <= 0) throw std::invalid_argument("calibration: the image size must be positive");
  CheckLayout(correspondences, settings);
  Matrix34 projection = NormalizeProjection(NormalizedDlt(correspondences, settings));
  projection = NormalizeProjection(RefineReprojection(projection, correspondences, settings.refinement_iterations,
                                                      settings.refinement_tolerance_px));
  for (const Correspondence& c : correspondences) {
    if (Project(projection, c.head_m).depth_m <= 0)
      throw CalibrationError("calibration: a target lies behind the camera M was solved for (mismatched pairs?)");
  }
  CameraCalibration calibration;
  calibration.projection = projection;
  const ReprojectionError error = MeasureReprojection(projection, correspondences);
  calibration.reprojection_rms_px = error.rms_px;
  calibration.reprojection_max_px = error.max_px;
  calibration.correspondences = static_cast<std::uint32_t>(correspondences.size());
  calibration.width_px = width_px;
  calibration.height_px = height_px;
  return calibration;
}

}  // namespace vantage::thermal_model
