// `basement`: like MoPATD's test site, ≈ 850 m² at 3.15 m: four large rooms and a corridor joined by doors, 24 columns.
#include "sim/worlds/corridor_building.hpp"

namespace vantage::sim {

World MakeBasement(std::uint64_t seed) { return MakeCorridorBuilding("basement", CorridorBuildingSettings{}, seed); }

}  // namespace vantage::sim
