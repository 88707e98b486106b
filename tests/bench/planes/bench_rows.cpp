#include "bench_rows.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace vantage::bench {
namespace {

std::string Text(const Spread& spread, double scale, const char* format) {
  if (spread.count == 0) return "-";
  return fmt::format(fmt::runtime(format), spread.median * scale, spread.max * scale);
}

double Share(std::size_t part, std::size_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}

nlohmann::json SpreadJson(const Spread& spread) {
  if (spread.count == 0) return nullptr;
  return {{"median", spread.median}, {"max", spread.max}, {"count", spread.count}};
}

}  // namespace

Spread SpreadOf(std::vector<double> values) {
  Spread spread;
  spread.count = values.size();
  if (values.empty()) return spread;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  spread.median = values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
  spread.max = values.back();
  return spread;
}

void PrintTable(const std::vector<MethodRow>& rows, double min_area_m2) {
  std::printf(
      "\n| world | method | scans | planes | GT structural planes >= %.0f m2 found (over-segmented) | dc mm "
      "(median/max) | dv mm | "
      "a deg | labelled area | boundary mm | false planes: structural (mislabelled) / other | update per scan s "
      "(median/max) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      min_area_m2);
  for (const MethodRow& row : rows) {
    std::printf(
        "| %s | %s | %d | %zu | %zu/%zu (%.1f %%) (%zu) | %s | %s | %s | %.1f %% of %.0f m2 | %s | %zu (%zu) / %zu | "
        "%s |\n",
        row.world.c_str(), row.method.c_str(), row.scans, row.planes, row.structural_found, row.structural_total,
        100.0 * Share(row.structural_found, row.structural_total), row.over_segmented,
        Text(row.dc_m, 1000.0, "{:.1f}/{:.1f}").c_str(), Text(row.dv_m, 1000.0, "{:.1f}/{:.1f}").c_str(),
        Text(row.angle_deg, 1.0, "{:.2f}/{:.2f}").c_str(), 100.0 * row.labelled_area_share,
        row.visible_structural_area_m2, Text(row.boundary_m, 1000.0, "{:.0f}/{:.0f}").c_str(), row.false_structural,
        row.false_structural_on_other_surface, row.false_other, Text(row.update_s, 1.0, "{:.3f}/{:.3f}").c_str());
  }
  std::fflush(stdout);
}

void WriteCsv(const std::vector<MethodRow>& rows, const std::string& path) {
  std::ofstream csv(path);
  csv << "world,seed,method,scans,planes,structural_found,structural_total,over_segmented,dc_median_m,dc_max_m,dv_"
         "median_m,"
         "dv_max_m,angle_median_deg,angle_max_deg,labelled_area_share,boundary_median_m,boundary_max_m,"
         "visible_structural_area_m2,false_structural,false_structural_on_other_surface,false_other,update_median_s,"
         "update_max_s,update_total_s\n";
  for (const MethodRow& row : rows) {
    csv << fmt::format(
        "{},{},{},{},{},{},{},{:.5f},{:.5f},{:.5f},{:.5f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.2f},{},{},{},"
        "{:.4f},{:.4f},{:.3f}\n",
        row.world, row.seed, row.method, row.scans, row.planes, row.structural_found, row.structural_total,
        row.dc_m.median, row.dc_m.max, row.dv_m.median, row.dv_m.max, row.angle_deg.median, row.angle_deg.max,
        row.labelled_area_share, row.boundary_m.median, row.boundary_m.max, row.visible_structural_area_m2,
        row.false_structural, row.false_structural_on_other_surface, row.false_other, row.update_s.median,
        row.update_s.max, row.total_s);
  }
}

void WriteJson(const std::vector<MethodRow>& rows, const std::string& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const MethodRow& row : rows) {
    out.push_back({{"world", row.world},
                   {"seed", row.seed},
                   {"method", row.method},
                   {"scans", row.scans},
                   {"planes", row.planes},
                   {"structural_found", row.structural_found},
                   {"structural_total", row.structural_total},
                   {"over_segmented", row.over_segmented},
                   {"dc_m", SpreadJson(row.dc_m)},
                   {"dv_m", SpreadJson(row.dv_m)},
                   {"angle_deg", SpreadJson(row.angle_deg)},
                   {"labelled_area_share", row.labelled_area_share},
                   {"boundary_m", SpreadJson(row.boundary_m)},
                   {"visible_structural_area_m2", row.visible_structural_area_m2},
                   {"false_structural", row.false_structural},
                   {"false_structural_on_other_surface", row.false_structural_on_other_surface},
                   {"false_other", row.false_other},
                   {"update_s", SpreadJson(row.update_s)},
                   {"update_total_s", row.total_s}});
  }
  std::ofstream(path) << out.dump(2) << "\n";
}

}  // namespace vantage::bench
