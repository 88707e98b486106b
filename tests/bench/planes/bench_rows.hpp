#pragma once

// One row of the plane benchmark's table (a world and a method), and the table, CSV and JSON written from the rows.

#include <cstdint>
#include <string>
#include <vector>

namespace vantage::bench {

// The median and the largest of a set of values; count 0 prints as "-".
struct Spread {
  double median = 0.0;
  double max = 0.0;
  std::size_t count = 0;
};
Spread SpreadOf(std::vector<double> values);

struct MethodRow {
  std::string world;
  std::uint64_t seed = 0;
  std::string method;  // "plane map" or "PCL baseline"
  int scans = 0;
  std::size_t planes = 0;  // planes the method reported
  // Ground-truth structural planes (wall, floor, ceiling) of at least the minimum area, visible to the scans.
  std::size_t structural_found = 0;
  std::size_t structural_total = 0;
  std::size_t over_segmented = 0;  // found planes reported in more pieces than they have visible patches
  // The wall-climbing paper's indexes over the found ground-truth planes (IV.B): centre distance dc, largest vertex
  // distance from the ground-truth plane dv, the angle between the normals a.
  Spread dc_m, dv_m, angle_deg;
  double labelled_area_share = 0.0;  // of the visible structural area, covered by a plane of the right label
  double visible_structural_area_m2 = 0.0;
  Spread boundary_m;  // symmetric Hausdorff distance between the outlines
  std::size_t false_structural =
      0;  // reported wall, floor or ceiling planes true to no ground-truth plane of their label
  std::size_t false_structural_on_other_surface = 0;  // of them, on a surface of another class (mislabelled)
  std::size_t false_other = 0;                        // reported "other" planes true to no ground-truth plane at all
  Spread update_s;                                    // time per scan of the model update
  double total_s = 0.0;                               // all updates of the mission together
};

void PrintTable(const std::vector<MethodRow>& rows, double min_area_m2);
void WriteCsv(const std::vector<MethodRow>& rows, const std::string& path);
void WriteJson(const std::vector<MethodRow>& rows, const std::string& path);

}  // namespace vantage::bench
