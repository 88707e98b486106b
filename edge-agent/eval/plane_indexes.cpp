#include "eval/plane_indexes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tbb/parallel_for.h>

#include "vantage/geometry/kdtree.hpp"
#include "vantage/geometry/statistics.hpp"
#include "vantage/thermal_model/plane_projection.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::eval {

namespace {

using thermal_model::PlaneLabel;
using thermal_model::Polygon2;

// Even-odd containment in a polygon with holes, its edges binned into horizontal bands so a test crosses only the
// edges of its band (the ground truth's samples are millions, tested against every nearby estimated polygon).
class BandedPolygon {
 public:
  BandedPolygon() = default;
  explicit BandedPolygon(const Polygon2& polygon) {
    const auto add_ring = [&](const std::vector<Eigen::Vector2d>& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) edges_.push_back({ring[i], ring[(i + 1) % ring.size()]});
    };
    if (polygon.outline.size() < 3) return;
    add_ring(polygon.outline);
    for (const auto& hole : polygon.holes) {
      if (hole.size() >= 3) add_ring(hole);
    }
    low_v_ = INFINITY;
    double high_v = -INFINITY;
    for (const auto& [a, b] : edges_) {
      low_v_ = std::min({low_v_, a.y(), b.y()});
      high_v = std::max({high_v, a.y(), b.y()});
    }
    const std::size_t band_count = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(edges_.size())));
    band_m_ = std::max((high_v - low_v_) / static_cast<double>(band_count), 1e-9);
    bands_.resize(band_count);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const auto [a, b] = edges_[e];
      for (std::size_t band = Band(std::min(a.y(), b.y())); band <= Band(std::max(a.y(), b.y())); ++band) {
        bands_[band].push_back(static_cast<std::uint32_t>(e));
      }
    }
  }

  bool Contains(const Eigen::Vector2d& point) const {
    if (bands_.empty() || point.y() < low_v_ || point.y() > low_v_ + band_m_ * static_cast<double>(bands_.size())) {
      return false;
    }
    bool inside = false;
    for (const std::uint32_t e : bands_[Band(point.y())]) {
      const auto& [a, b] = edges_[e];
      if ((a.y() > point.y()) != (b.y() > point.y()) &&
          point.x() < a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
        inside = !inside;
      }
    }
    return inside;
  }

 private:
  std::size_t Band(double v) const {
    const double at = std::floor((v - low_v_) / band_m_);
    return std::min(bands_.size() - 1, static_cast<std::size_t>(std::max(0.0, at)));
  }

  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges_;
  std::vector<std::vector<std::uint32_t>> bands_;
  double low_v_ = 0.0;
  double band_m_ = 1.0;
};

// An estimated plane ready for the tests: its unit normal, its polygon in its own frame, and its extent.
struct Estimated {
  Eigen::Vector3d normal;
  double offset_m = 0.0;
  thermal_model::PlaneFrame frame;
  Polygon2 polygon;
  BandedPolygon inside;
  double area_m2 = 0.0;
  Eigen::AlignedBox3d box;  // the vertexes' box, grown by the match distance
  PlaneLabel label = PlaneLabel::kOther;
};

Estimated Prepare(const thermal_model::Plane& plane, double match_distance_m) {
  Estimated estimated;
  const double length = plane.normal.norm();
  estimated.normal = length > 0.0 ? Eigen::Vector3d(plane.normal / length) : Eigen::Vector3d::UnitZ();
  estimated.offset_m = length > 0.0 ? plane.offset_m / length : plane.offset_m;
  estimated.label = plane.label;
  const Eigen::Vector3d near = plane.vertices.empty() ? plane.centroid : plane.vertices.front();
  estimated.frame = thermal_model::FrameOnPlane(estimated.normal, estimated.offset_m, near);
  estimated.polygon.outline = thermal_model::ProjectOntoPlane(plane.vertices, estimated.frame);
  for (const auto& hole : plane.holes)
    estimated.polygon.holes.push_back(thermal_model::ProjectOntoPlane(hole, estimated.frame));
  estimated.area_m2 = thermal_model::Area(estimated.polygon);
  estimated.inside = BandedPolygon(estimated.polygon);
  for (const auto& vertex : plane.vertices) estimated.box.extend(vertex);
  if (!estimated.box.isEmpty()) {
    estimated.box.min().array() -= match_distance_m;
    estimated.box.max().array() += match_distance_m;
  }
  return estimated;
}

// How a ground-truth plane's visible samples fall on the estimated planes.
struct Overlaps {
  std::vector<std::pair<int, double>> area_by_plane;  // (estimated index, area of samples on it)
  double covered_m2 = 0.0;                            // on any of them
  double labelled_m2 = 0.0;                           // on one with the ground truth's label
};

// Over the estimated planes `only` lists (all when it is null).
Overlaps Overlap(const GroundTruthPlane& truth, const std::vector<Estimated>& estimated,
                 const PlaneScoreSettings& settings, const std::vector<int>* only = nullptr) {
  Overlaps overlaps;
  if (truth.visible_samples.empty()) return overlaps;
  Eigen::AlignedBox3d truth_box;
  for (const auto& sample : truth.visible_samples) truth_box.extend(sample);
  // The samples in order of x, so each estimated plane visits only those within its box's x range.
  std::vector<std::uint32_t> by_x(truth.visible_samples.size());
  std::iota(by_x.begin(), by_x.end(), 0u);
  std::sort(by_x.begin(), by_x.end(), [&](std::uint32_t a, std::uint32_t b) {
    return truth.visible_samples[a].x() < truth.visible_samples[b].x();
  });
  const double cos_limit = std::cos(settings.match_angle_deg * M_PI / 180.0);
  std::vector<std::uint8_t> covered(truth.visible_samples.size(), 0), labelled(truth.visible_samples.size(), 0);
  for (std::size_t e = 0; e < estimated.size(); ++e) {
    const Estimated& plane = estimated[e];
    if (only != nullptr && std::find(only->begin(), only->end(), static_cast<int>(e)) == only->end()) continue;
    if (plane.polygon.outline.size() < 3 || plane.normal.dot(truth.normal) < cos_limit) continue;
    if (!plane.box.intersects(truth_box)) continue;
    double area = 0.0;
    const auto first = std::lower_bound(by_x.begin(), by_x.end(), plane.box.min().x(),
                                        [&](std::uint32_t i, double x) { return truth.visible_samples[i].x() < x; });
    for (auto it = first; it != by_x.end() && truth.visible_samples[*it].x() <= plane.box.max().x(); ++it) {
      const std::size_t i = *it;
      const Eigen::Vector3d& sample = truth.visible_samples[i];
      if (!plane.box.contains(sample)) continue;
      if (std::abs(plane.normal.dot(sample) - plane.offset_m) > settings.match_distance_m) continue;
      const Eigen::Vector3d relative = sample - plane.frame.origin;
      if (!plane.inside.Contains({relative.dot(plane.frame.axis_u), relative.dot(plane.frame.axis_v)})) continue;
      area += truth.visible_sample_area_m2[i];
      covered[i] = 1;
      if (plane.label == truth.label) labelled[i] = 1;
    }
    if (area > 0.0) overlaps.area_by_plane.push_back({static_cast<int>(e), area});
  }
  for (std::size_t i = 0; i < covered.size(); ++i) {
    overlaps.covered_m2 += covered[i] ? truth.visible_sample_area_m2[i] : 0.0;
    overlaps.labelled_m2 += labelled[i] ? truth.visible_sample_area_m2[i] : 0.0;
  }
  return overlaps;
}

// Points every `step_m` along each ring of the polygons, in their 2D frame.
std::vector<Eigen::Vector2d> SampleOutlines(const std::vector<Polygon2>& polygons, double step_m) {
  std::vector<Eigen::Vector2d> points;
  const auto ring_points = [&](const std::vector<Eigen::Vector2d>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Eigen::Vector2d a = ring[i];
      const Eigen::Vector2d b = ring[(i + 1) % ring.size()];
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
      for (int k = 0; k < steps; ++k) points.push_back(a + (b - a) * (static_cast<double>(k) / steps));
    }
  };
  for (const Polygon2& polygon : polygons) {
    ring_points(polygon.outline);
    for (const auto& hole : polygon.holes) ring_points(hole);
  }
  return points;
}

double DirectedHausdorff(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to) {
  std::vector<Eigen::Vector3d> targets;
  targets.reserve(to.size());
  for (const auto& point : to) targets.emplace_back(point.x(), point.y(), 0.0);
  const PointKdTree tree(targets);
  double largest = 0.0;
  for (const auto& point : from) {
    std::uint32_t nearest = 0;
    double distance2 = 0.0;
    if (tree.KNearest({point.x(), point.y(), 0.0}, 1, &nearest, &distance2) == 1)
      largest = std::max(largest, distance2);
  }
  return std::sqrt(largest);
}

// The symmetric Hausdorff distance between the ground truth's visible outline and the outlines of its pieces, all in
// the ground-truth plane's frame (the estimated vertexes projected onto it).
double BoundaryError(const GroundTruthPlane& truth, const std::vector<const thermal_model::Plane*>& pieces,
                     double step_m) {
  std::vector<Polygon2> projected;
  for (const thermal_model::Plane* plane : pieces) {
    if (plane->vertices.size() < 3) continue;
    Polygon2 polygon;
    polygon.outline = thermal_model::ProjectOntoPlane(plane->vertices, truth.frame);
    for (const auto& hole : plane->holes) polygon.holes.push_back(thermal_model::ProjectOntoPlane(hole, truth.frame));
    projected.push_back(std::move(polygon));
  }
  if (truth.visible_outline.empty() || projected.empty()) return INFINITY;
  const auto truth_points = SampleOutlines(truth.visible_outline, step_m);
  const auto estimated_points = SampleOutlines(projected, step_m);
  return std::max(DirectedHausdorff(truth_points, estimated_points), DirectedHausdorff(estimated_points, truth_points));
}

// The estimated planes true to a ground-truth plane: facing its way, with at least true_min_share of their area
// covered by its visible samples lying on them.
std::vector<int> Pieces(const Overlaps& overlaps, const std::vector<Estimated>& estimated,
                        const PlaneScoreSettings& settings) {
  std::vector<int> pieces;
  for (const auto& [e, area] : overlaps.area_by_plane) {
    if (area >= settings.true_min_share * estimated[static_cast<std::size_t>(e)].area_m2) pieces.push_back(e);
  }
  return pieces;
}

PlaneIndexes Index(const GroundTruthPlane& truth, const Overlaps& overlaps, const std::vector<int>& pieces,
                   double pieces_cover_m2, const std::vector<Estimated>& estimated,
                   const std::vector<thermal_model::Plane>& planes, const PlaneScoreSettings& settings) {
  PlaneIndexes indexes;
  indexes.ground_truth_id = truth.id;
  indexes.label = truth.label;
  indexes.visible_area_m2 = truth.visible_area_m2;
  indexes.visible_patches = truth.visible_outline.size();
  indexes.pieces = pieces.size();
  if (truth.visible_area_m2 <= 0.0 || pieces.empty()) return indexes;
  double best = 0.0;
  for (const auto& [e, area] : overlaps.area_by_plane) {
    if (area > best && std::find(pieces.begin(), pieces.end(), e) != pieces.end()) {
      best = area;
      indexes.matched = e;
    }
  }
  indexes.matched_share = best / truth.visible_area_m2;
  indexes.coverage_share = pieces_cover_m2 / truth.visible_area_m2;
  indexes.found = indexes.coverage_share >= settings.found_min_share;
  indexes.label_correct = planes[static_cast<std::size_t>(indexes.matched)].label == truth.label;
  // The ground-truth plane's estimate is the union of its pieces: their area-weighted centre, their farthest vertex,
  // their largest angle, their outlines.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double area = 0.0;
  std::vector<const thermal_model::Plane*> piece_planes;
  for (const int e : pieces) {
    const Estimated& piece = estimated[static_cast<std::size_t>(e)];
    const thermal_model::Plane& plane = planes[static_cast<std::size_t>(e)];
    piece_planes.push_back(&plane);
    moment += piece.area_m2 * thermal_model::LiftFromPlane(thermal_model::AreaCentroid(piece.polygon), piece.frame);
    area += piece.area_m2;
    const auto farthest = [&](const std::vector<Eigen::Vector3d>& ring) {
      for (const auto& vertex : ring) {
        indexes.vertex_distance_m =
            std::max(indexes.vertex_distance_m, std::abs(truth.normal.dot(vertex) - truth.offset_m));
      }
    };
    farthest(plane.vertices);
    for (const auto& hole : plane.holes) farthest(hole);
    indexes.angle_deg =
        std::max(indexes.angle_deg, std::acos(std::clamp(piece.normal.dot(truth.normal), -1.0, 1.0)) * 180.0 / M_PI);
  }
  indexes.centre_distance_m = area > 0.0 ? (moment / area - truth.visible_centroid).norm() : INFINITY;
  indexes.boundary_error_m = BoundaryError(truth, piece_planes, settings.boundary_step_m);
  return indexes;
}

void Summarise(PlaneMapScore& score) {
  std::vector<double> centre, vertex, angle, boundary;
  for (const PlaneIndexes& plane : score.planes) {
    if (!plane.found) continue;
    centre.push_back(plane.centre_distance_m);
    vertex.push_back(plane.vertex_distance_m);
    angle.push_back(plane.angle_deg);
    boundary.push_back(plane.boundary_error_m);
  }
  const auto largest = [](const std::vector<double>& values) {
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
  };
  score.centre_distance_median_m = Median(centre);
  score.centre_distance_max_m = largest(centre);
  score.vertex_distance_median_m = Median(vertex);
  score.vertex_distance_max_m = largest(vertex);
  score.angle_median_deg = Median(angle);
  score.angle_max_deg = largest(angle);
  score.boundary_error_median_m = Median(boundary);
  score.boundary_error_max_m = largest(boundary);
  score.found = centre.size();
  score.found_share = score.judged > 0 ? static_cast<double>(score.found) / static_cast<double>(score.judged) : 0.0;
  score.labelled_area_share =
      score.visible_structural_area_m2 > 0.0 ? score.labelled_area_m2 / score.visible_structural_area_m2 : 0.0;
}

}  // namespace

PlaneMapScore ScorePlanes(const std::vector<GroundTruthPlane>& ground_truth,
                          const std::vector<thermal_model::Plane>& estimated, const PlaneScoreSettings& settings) {
  std::vector<Estimated> prepared;
  prepared.reserve(estimated.size());
  for (const auto& plane : estimated) prepared.push_back(Prepare(plane, settings.match_distance_m));

  PlaneMapScore score;
  // Per estimated plane: whether it is true to a ground-truth plane of its own label, and to one of any label.
  std::vector<std::uint8_t> true_to_label(estimated.size(), 0), true_to_any(estimated.size(), 0);
  std::vector<Overlaps> overlaps_of(ground_truth.size());
  std::vector<std::vector<int>> pieces_of(ground_truth.size());
  std::vector<double> pieces_cover_m2(ground_truth.size(), 0.0);
  tbb::parallel_for(std::size_t{0}, ground_truth.size(), [&](std::size_t g) {
    overlaps_of[g] = Overlap(ground_truth[g], prepared, settings);
    pieces_of[g] = Pieces(overlaps_of[g], prepared, settings);
    if (!pieces_of[g].empty())
      pieces_cover_m2[g] = Overlap(ground_truth[g], prepared, settings, &pieces_of[g]).covered_m2;
  });
  for (std::size_t g = 0; g < ground_truth.size(); ++g) {
    const GroundTruthPlane& truth = ground_truth[g];
    for (const int e : pieces_of[g]) {
      true_to_any[static_cast<std::size_t>(e)] = 1;
      if (prepared[static_cast<std::size_t>(e)].label == truth.label) true_to_label[static_cast<std::size_t>(e)] = 1;
    }
    if (!truth.structural()) continue;
    score.visible_structural_area_m2 += truth.visible_area_m2;
    score.labelled_area_m2 += overlaps_of[g].labelled_m2;
    if (truth.visible_area_m2 < settings.min_visible_area_m2) continue;
    ++score.judged;
    score.planes.push_back(
        Index(truth, overlaps_of[g], pieces_of[g], pieces_cover_m2[g], prepared, estimated, settings));
    const PlaneIndexes& indexes = score.planes.back();
    if (indexes.found && indexes.pieces > std::max<std::size_t>(1, indexes.visible_patches)) ++score.over_segmented;
  }
  std::vector<int> false_other;
  for (std::size_t e = 0; e < estimated.size(); ++e) {
    if (estimated[e].label == PlaneLabel::kOther) {
      if (!true_to_any[e]) false_other.push_back(static_cast<int>(e));
    } else if (!true_to_label[e]) {
      ++score.false_structural;
      if (true_to_any[e]) ++score.false_structural_on_other_surface;
      score.false_plane_indexes.push_back(static_cast<int>(e));
    }
  }
  score.false_other = false_other.size();
  score.false_plane_indexes.insert(score.false_plane_indexes.end(), false_other.begin(), false_other.end());
  Summarise(score);
  return score;
}

std::vector<thermal_model::Plane> PlanesInWorld(const std::vector<thermal_model::Plane>& planes_mission,
                                                const Eigen::Isometry3d& world_from_mission) {
  std::vector<thermal_model::Plane> planes = planes_mission;
  for (thermal_model::Plane& plane : planes) {
    plane.normal = world_from_mission.linear() * plane.normal;
    plane.offset_m += plane.normal.dot(world_from_mission.translation());
    plane.centroid = world_from_mission * plane.centroid;
    for (auto& vertex : plane.vertices) vertex = world_from_mission * vertex;
    for (auto& hole : plane.holes) {
      for (auto& vertex : hole) vertex = world_from_mission * vertex;
    }
  }
  return planes;
}

}  // namespace vantage::eval
