#pragma once

#include <optional>
#include <vector>

#include "vantage/thermal_model/plane.hpp"

namespace vantage::thermal_model {

// The building's floor and ceiling levels as the map's own horizontal planes give them: the lowest up-facing level
// and the highest down-facing level that hold a large share of their kind's area (a table top or a beam's underside
// never does). Levels are heights within kLevelToleranceM of each other, summed by area.
struct BuildingLevels {
  std::optional<double> floor_z_m;
  std::optional<double> ceiling_z_m;
};
BuildingLevels FindLevels(const std::vector<Plane>& planes);

// The role MoPATD's SVM plays, by rules on orientation, height in the building and extent (MoPATD 58.3):
//  - floor: normal within 10° of +Z, at the floor level;
//  - ceiling: normal within 10° of −Z, at the ceiling level;
//  - wall: normal within 10° of horizontal, rising over at least half the floor-to-ceiling height and reaching up to
//    near the ceiling (a shelf or a cabinet side stops short of it), at least 1 m wide (a column's or a pilaster's
//    face is narrower) and 0.5 m²;
//  - other: the rest (table tops, shelves, duct faces, beams' undersides, small or short planes).
// The confidence (0..1) is how clearly the deciding rules hold: 1 when every margin is wide, towards 0.5 when a rule
// holds only just, and for `other` how far the plane is from every structural rule.
void LabelPlanes(std::vector<Plane>& planes);

}  // namespace vantage::thermal_model
