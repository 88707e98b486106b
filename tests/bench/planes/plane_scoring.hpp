#pragma once

// The benchmark's bridge to the evaluator: the world's ground-truth planes (eval/plane_ground_truth.hpp) restricted
// to what the mission's scans saw, and a method's planes scored against them (eval/plane_indexes.hpp) into a row.

#include <vector>

#include <Eigen/Core>

#include "bench_rows.hpp"
#include "eval/plane_ground_truth.hpp"
#include "eval/plane_indexes.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/thermal_model/plane.hpp"

namespace vantage::bench {

struct PlaneTruth {
  std::vector<eval::GroundTruthPlane> planes;
  eval::PlaneScoreSettings scoring;
};

// The mesh's planar regions and the part of each the combined cloud (world frame) saw; judged from min_area_m2 of
// visible area.
PlaneTruth MakePlaneTruth(const sim::World& world, const std::vector<Eigen::Vector3f>& combined, double min_area_m2);
// Scores the planes (the mission frame is the world frame: true poses) and fills the row's precision figures. With
// `detail`, prints every judged ground-truth plane's indexes and every false plane.
eval::PlaneMapScore ScoreInto(const PlaneTruth& truth, const std::vector<thermal_model::Plane>& planes, MethodRow& row,
                              bool detail);
// The baseline's planes labelled by the plane map's own rules (plane_labels.hpp), so labels compare the geometry.
std::vector<thermal_model::Plane> LabelBaseline(std::vector<thermal_model::Plane> planes);

}  // namespace vantage::bench
