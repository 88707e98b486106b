#include "settings_flags.hpp"

#include <fmt/format.h>

namespace vantage::thermal_model {
namespace {

struct RealField {
  const char* flag;
  double PlaneMapSettings::*field;
  const char* help;
};
struct CountField {
  const char* flag;
  int PlaneMapSettings::*field;
  const char* help;
};

const std::vector<RealField>& RealFields() {
  static const std::vector<RealField> fields = {
      {"voxel-size-m", &PlaneMapSettings::voxel_size_m, "voxel filter cell"},
      {"outlier-stddev", &PlaneMapSettings::outlier_stddev, "statistical outlier removal: standard deviations kept"},
      {"normal-radius-m", &PlaneMapSettings::normal_radius_m, "neighbourhood of a normal"},
      {"smoothness-angle-deg", &PlaneMapSettings::smoothness_angle_deg, "region growing: largest normal change"},
      {"max-curvature", &PlaneMapSettings::max_curvature, "region growing: seeds and members flatter than this"},
      {"ransac-distance-m", &PlaneMapSettings::ransac_distance_m, "RANSAC inlier distance"},
      {"merge-angle-deg", &PlaneMapSettings::merge_angle_deg, "coplanar regions merge within this angle"},
      {"merge-offset-m", &PlaneMapSettings::merge_offset_m, "... and this offset"},
      {"hull-cell-m", &PlaneMapSettings::hull_cell_m, "concave hull cell"},
      {"closing-gap-m", &PlaneMapSettings::closing_gap_m, "sampling gaps narrower than this are closed"},
      {"simplify-tolerance-m", &PlaneMapSettings::simplify_tolerance_m, "Douglas-Peucker tolerance"},
      {"min-plane-area-m2", &PlaneMapSettings::min_plane_area_m2, "smaller planes are not reported"},
      {"pose-follow-m", &PlaneMapSettings::pose_follow_m, "a scan moved further than this is re-inserted"},
      {"pose-follow-deg", &PlaneMapSettings::pose_follow_deg, "... or turned further than this"},
  };
  return fields;
}

const std::vector<CountField>& CountFields() {
  static const std::vector<CountField> fields = {
      {"outlier-neighbours", &PlaneMapSettings::outlier_neighbours, "statistical outlier removal: neighbours"},
      {"min-region-voxels", &PlaneMapSettings::min_region_voxels, "region growing: smallest region"},
      {"ransac-iterations", &PlaneMapSettings::ransac_iterations, "RANSAC iterations per region"},
  };
  return fields;
}

}  // namespace

std::vector<FlagSpec> PlaneMapFlagSpecs() {
  const PlaneMapSettings defaults;
  std::vector<FlagSpec> specs;
  for (const RealField& field : RealFields()) {
    specs.push_back({field.flag, fmt::format("{}", defaults.*field.field), field.help, ""});
  }
  for (const CountField& field : CountFields()) {
    specs.push_back({field.flag, fmt::format("{}", defaults.*field.field), field.help, ""});
  }
  return specs;
}

PlaneMapSettings PlaneMapSettingsFrom(const Flags& flags) {
  PlaneMapSettings settings;
  for (const RealField& field : RealFields()) settings.*field.field = flags.GetDouble(field.flag);
  for (const CountField& field : CountFields()) {
    const long value = flags.GetInt(field.flag);
    // Outside int's range is out of every field's range too: Validate says so with the field's own words.
    settings.*field.field = value > 1000000000L || value < -1000000000L ? -1 : static_cast<int>(value);
  }
  return settings;
}

}  // namespace vantage::thermal_model
