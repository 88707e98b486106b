#include "vantage/thermal_model/plane.hpp"

namespace vantage::thermal_model {

std::string_view LabelName(PlaneLabel label) {
  switch (label) {
    case PlaneLabel::kWall:
      return "wall";
    case PlaneLabel::kFloor:
      return "floor";
    case PlaneLabel::kCeiling:
      return "ceiling";
    case PlaneLabel::kOther:
      break;
  }
  return "other";
}

}  // namespace vantage::thermal_model
