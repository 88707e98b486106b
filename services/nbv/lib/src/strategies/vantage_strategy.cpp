#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "vantage/nbv/stopping.hpp"
#include "vantage/nbv/strategy.hpp"
#include "vantage/nbv/surface_gain.hpp"

namespace vantage::nbv {
namespace {

// Vantage's planner: a view is worth what it adds to the surface the scans have captured so far (sampling density
// from range and incidence, faces seen poorly or not at all, frontier voxels next to surfaces), decayed by the driven
// path length, and penalized when it could not be registered. It stops when the best view adds too small a share of
// the surface captured (around it), unless a view would still open unexplored space.
class VantageStrategy final : public PlanningStrategy {
 public:
  explicit VantageStrategy(const NbvSettings& settings) : settings_(settings) {}

  void Prepare(const VoxelGrid& voxels, const std::vector<ScanViewpoint>& viewpoints, NbvPlan& plan) override {
    voxels_ = &voxels;
    viewpoints_ = viewpoints;
    surface_ = EstimateSurfaceField(voxels, viewpoints, SurfaceGainSettingsOf(settings_));
    for (float captured : surface_->captured) plan.captured_faces += captured;
    plan.timings.captured_s = surface_->captured_s;
    plan.timings.stale_s = surface_->stale_s;
  }

  // A scan from (nearly) where one was taken repeats it and adds nothing the estimate may still promise.
  bool Admits(const Eigen::Vector2d& xy) const override {
    for (const ScanViewpoint& viewpoint : viewpoints_)
      if ((viewpoint.origin.head<2>() - xy).norm() < settings_.revisit_radius_m) return false;
    return true;
  }

  std::vector<ScoredCandidate> Score(const ScoringContext& context,
                                     const std::vector<std::size_t>& cells) const override {
    PlacedCandidates placed = PlaceCandidates(context, cells);
    const std::vector<SurfaceView> views =
        EstimateSurfaceViewsParallel(context.voxels, *surface_, placed.origins, SurfaceGainSettingsOf(settings_));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      ScoredCandidate& candidate = placed.candidates[i];
      candidate.gain = views[i].base.gain;
      candidate.surface_gain = views[i].surface_gain;
      candidate.unknown_gain = views[i].unknown_gain;
      candidate.value = views[i].value();
      candidate.expected_overlap = views[i].base.expected_overlap();
      candidate.distance_m = candidate.path_length_m;
      candidate.score = candidate.value * std::exp(-settings_.lambda_per_m * candidate.distance_m);
      // A view the scan could not be registered from is worth little, whatever it would reveal. The penalty is
      // steep but soft, so a map with no well-overlapping candidate still yields its most registrable view.
      if (candidate.expected_overlap < settings_.min_expected_overlap)
        candidate.score *= std::pow(candidate.expected_overlap / settings_.min_expected_overlap, 4);
    }
    return std::move(placed.candidates);
  }

  std::optional<std::string> StopReason(const std::vector<ScoredCandidate>& scored, NbvPlan& plan) const override {
    double best_value = 0.0;
    for (const ScoredCandidate& candidate : scored) best_value = std::max(best_value, candidate.value);
    plan.best_value = best_value;
    plan.stop_threshold = settings_.stop_surface_fraction * plan.captured_faces;
    // The captured surface the share is of: all of it, or (stop_window_m) the part around the deciding view.
    double captured_faces = plan.captured_faces;
    if (settings_.stop_window_m > 0.0) {
      // The view that adds the most for the surface captured around it decides (at least the paper's threshold).
      const CapturedNearby nearby(*voxels_, surface_->captured);
      double best_ratio = -1.0;
      for (const ScoredCandidate& c : scored) {
        const double around = nearby.Around(c.xy, settings_.stop_window_m);
        const double threshold =
            std::max(settings_.stop_surface_fraction * around, static_cast<double>(settings_.stop_unknown_voxels));
        if (c.value / threshold > best_ratio) {
          best_ratio = c.value / threshold;
          plan.best_value = c.value;
          plan.stop_threshold = threshold;
          captured_faces = around;
        }
      }
    }
    // While some view would still open unexplored space (a room behind a door), the phase goes on, to the best of
    // those views (Choose): exploring first and finishing the surfaces after saves driving back and forth, and one
    // view through a door sees only part of the room it opens, so its one-scan gain undervalues it.
    if (Exploring(plan) || !(plan.best_value < plan.stop_threshold)) return std::nullopt;
    const double face_m2 = settings_.resolution_m * settings_.resolution_m;
    const std::string where =
        settings_.stop_window_m > 0.0 ? fmt::format("within {:.3g} m of it", settings_.stop_window_m) : "so far";
    const bool floored = plan.stop_threshold > settings_.stop_surface_fraction * captured_faces;
    if (floored) {
      return fmt::format(
          "the best view adds {:.3g} m² of surface, below stop_unknown_voxels ({} faces of {:.2f} m, {:.3g} m²), the "
          "least any view must add (its stop_surface_fraction {:.3g} % of the {:.4g} m² captured {} is less)",
          plan.best_value * face_m2, settings_.stop_unknown_voxels, settings_.resolution_m,
          plan.stop_threshold * face_m2, settings_.stop_surface_fraction * 100.0, captured_faces * face_m2, where);
    }
    return fmt::format(
        "the best view adds {:.3g} m² of surface, below stop_surface_fraction {:.3g} % of the {:.4g} m² captured {} "
        "({:.3g} m²)",
        plan.best_value * face_m2, settings_.stop_surface_fraction * 100.0, captured_faces * face_m2, where,
        plan.stop_threshold * face_m2);
  }

  const ScoredCandidate& Choose(const std::vector<ScoredCandidate>& scored, const NbvPlan& plan,
                                std::size_t) const override {
    if (!Exploring(plan)) return scored.front();
    return *std::find_if(scored.begin(), scored.end(),
                         [&](const ScoredCandidate& c) { return c.unknown_gain >= ExploreFaces(); });
  }

 private:
  // explore_unknown_m2 in voxel faces, the unit of the gain.
  double ExploreFaces() const {
    return settings_.explore_unknown_m2 / (settings_.resolution_m * settings_.resolution_m);
  }
  bool Exploring(const NbvPlan& plan) const { return ExploreFaces() > 0.0 && plan.best_unknown_gain >= ExploreFaces(); }

  const NbvSettings& settings_;
  const VoxelGrid* voxels_ = nullptr;
  std::vector<ScanViewpoint> viewpoints_;
  std::optional<SurfaceField> surface_;
};

}  // namespace

std::unique_ptr<PlanningStrategy> MakeVantageStrategy(const NbvSettings& settings) {
  return std::make_unique<VantageStrategy>(settings);
}

}  // namespace vantage::nbv
