#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "eval/plane_ground_truth.hpp"
#include "vantage/thermal_model/plane.hpp"

// The plane map's precision (wall-climbing paper IV.B) and what the paper leaves out, per ground-truth plane and for
// the whole map.
namespace vantage::eval {

struct PlaneScoreSettings {
  double min_visible_area_m2 = 1.0;  // ground-truth planes judged: visible area at least this
  double match_angle_deg = 15.0;     // an estimated plane can match when its normal is this close (same facing)
  double match_distance_m = 0.1;     // and a ground-truth sample counts as on it within this distance, inside it
  double found_min_share = 0.5;      // found: its pieces (see PlaneIndexes) hold this share of its visible area
  // An estimated plane is true to (a piece of) a ground-truth plane when that plane's visible samples lying on it (as
  // above) cover at least this share of the estimated plane's area; one true to none of its label is false.
  double true_min_share = 0.1;
  double boundary_step_m = 0.005;  // outlines are sampled this densely along their edges for the Hausdorff distance
};

// One ground-truth plane's indexes. Its estimate is the set of its pieces: the estimated planes true to it (facing
// its way within match_angle_deg, at least true_min_share of their area covered by its visible samples lying on them
// within match_distance_m). A plane the scans saw in several patches (a beam or a shelf shadowing it) is rightly
// several estimated planes, since one estimated plane is one connected polygon, so dc, dv, a and the boundary error
// are those of the union of its pieces, and `matched` is the piece holding most of it. A plane split into more pieces
// than it has visible patches is counted in PlaneMapScore::over_segmented.
struct PlaneIndexes {
  std::uint32_t ground_truth_id = 0;
  thermal_model::PlaneLabel label = thermal_model::PlaneLabel::kOther;
  double visible_area_m2 = 0.0;
  std::size_t visible_patches = 0;  // polygons of its visible outline
  bool found = false;               // its pieces hold at least found_min_share of the visible area
  int matched = -1;                 // index into the estimated planes of its largest piece, −1 when it has none
  std::size_t pieces = 0;
  double matched_share = 0.0;   // of the visible area, on the largest piece
  double coverage_share = 0.0;  // of the visible area, on any piece
  bool label_correct = false;   // the largest piece's label is the ground truth's
  // Eq. 6, but between area centroids: the visible part's and the pieces' (area-weighted). The paper averages
  // vertexes, which moves with how many vertexes Douglas–Peucker left on each side (a notch adds four on one edge)
  // rather than with where the surface is; area centroids compare the surfaces.
  double centre_distance_m = 0.0;  // dc
  double vertex_distance_m = 0.0;  // dv, Eq. 7: the largest distance of a piece's vertex (outline and holes) from
                                   // the ground-truth plane
  double angle_deg = 0.0;          // a, Eq. 8: between the normals (the largest over the pieces)
  double boundary_error_m = 0.0;   // the symmetric Hausdorff distance between the visible outline and the pieces'
                                   // outlines (every ring of both), in the ground-truth plane
};

// The whole map's figures, over the judged ground-truth planes (structural, visible area ≥ min_visible_area_m2).
struct PlaneMapScore {
  std::vector<PlaneIndexes> planes;  // one per judged ground-truth plane
  std::size_t judged = 0;
  std::size_t found = 0;
  double found_share = 0.0;
  std::size_t over_segmented = 0;  // found planes in more pieces than they have visible patches
  // Over the found planes.
  double centre_distance_median_m = 0.0, centre_distance_max_m = 0.0;
  double vertex_distance_median_m = 0.0, vertex_distance_max_m = 0.0;
  double angle_median_deg = 0.0, angle_max_deg = 0.0;
  double boundary_error_median_m = 0.0, boundary_error_max_m = 0.0;
  // Every visible structural ground-truth area (any size), and the part of it whose samples lie inside an estimated
  // polygon of the right label, within match_distance_m of it and facing the same way.
  double visible_structural_area_m2 = 0.0;
  double labelled_area_m2 = 0.0;
  double labelled_area_share = 0.0;
  // Estimated wall, floor or ceiling planes true to no ground-truth plane of their label (of them, those lying on a
  // surface of another class or label: mislabelled rather than invented), and estimated 'other' planes true to no
  // ground-truth plane at all.
  std::size_t false_structural = 0;
  std::size_t false_structural_on_other_surface = 0;
  std::size_t false_other = 0;
  std::vector<int> false_plane_indexes;  // into the estimated planes, the structural ones first
};

// Scores estimated planes (world frame; see PlanesInWorld) against the ground truth.
PlaneMapScore ScorePlanes(const std::vector<GroundTruthPlane>& ground_truth,
                          const std::vector<thermal_model::Plane>& estimated, const PlaneScoreSettings& settings = {});

// Planes of the mission frame moved into the world frame (normal, offset, centroid, vertexes and holes).
std::vector<thermal_model::Plane> PlanesInWorld(const std::vector<thermal_model::Plane>& planes_mission,
                                                const Eigen::Isometry3d& world_from_mission);

}  // namespace vantage::eval
