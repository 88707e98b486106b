#include "vantage/thermal_model/concave_hull.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "vantage/thermal_model/polygon_measures.hpp"

// The concave hull as a raster: the points are binned into square cells, the occupied cells closed morphologically
// (a dilation then an erosion by a square of half-width r cells fills every gap up to 2r cells wide and keeps the
// corners of rectangles square), and the boundary of each 4-connected patch traced along cell edges. Unlike an alpha
// shape this gives holes directly and costs one pass over the points plus one over the cells.
namespace vantage::thermal_model {

namespace {

struct Raster {
  int width = 0;
  int height = 0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // the corner of cell (0, 0)
  double cell_m = 0.0;
  std::vector<std::uint8_t> cells;     // 1 = filled
  std::vector<std::uint8_t> measured;  // 1 = a point fell in it (the closing fills others)
  // Per measured cell, the extremes (min u, max u, min v, max v) of its points relative to the cell's corner (floats
  // relative to the corner keep the per-cell memory small without losing precision).
  std::vector<Eigen::Vector4f> extremes;

  std::size_t Index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
  }
  bool Filled(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height && cells[Index(i, j)] != 0; }
};

// The points' cells, the grid centred on the points' bounding box so the binning overshoots it equally on both sides,
// with a margin of `margin` empty cells all round for the dilation.
Raster BinPoints(const std::vector<Eigen::Vector2d>& points, double cell_m, int margin) {
  Eigen::Vector2d low = points.front();
  Eigen::Vector2d high = points.front();
  for (const auto& point : points) {
    low = low.cwiseMin(point);
    high = high.cwiseMax(point);
  }
  const Eigen::Vector2d extent = high - low;
  const int cells_u = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_m - 1e-9)));
  const int cells_v = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_m - 1e-9)));
  Raster raster;
  raster.cell_m = cell_m;
  raster.width = cells_u + 2 * margin;
  raster.height = cells_v + 2 * margin;
  const Eigen::Vector2d slack(cells_u * cell_m - extent.x(), cells_v * cell_m - extent.y());
  raster.origin = low - slack / 2.0 - Eigen::Vector2d::Constant(margin * cell_m);
  const std::size_t cell_count = static_cast<std::size_t>(raster.width) * static_cast<std::size_t>(raster.height);
  raster.cells.assign(cell_count, 0);
  raster.extremes.resize(cell_count);  // read only where `measured` is set
  for (const auto& point : points) {
    const Eigen::Vector2d at = (point - raster.origin) / cell_m;
    const int i = std::clamp(static_cast<int>(std::floor(at.x())), margin, margin + cells_u - 1);
    const int j = std::clamp(static_cast<int>(std::floor(at.y())), margin, margin + cells_v - 1);
    const std::size_t index = raster.Index(i, j);
    const Eigen::Vector2f local = (point - raster.origin - cell_m * Eigen::Vector2d(i, j)).cast<float>();
    Eigen::Vector4f& extreme = raster.extremes[index];
    if (raster.cells[index] == 0) {
      extreme = Eigen::Vector4f(local.x(), local.x(), local.y(), local.y());
      raster.cells[index] = 1;
    } else {
      extreme = Eigen::Vector4f(std::min(extreme[0], local.x()), std::max(extreme[1], local.x()),
                                std::min(extreme[2], local.y()), std::max(extreme[3], local.y()));
    }
  }
  raster.measured = raster.cells;
  return raster;
}

// A square max (dilate) or min (erode) filter of half-width r, separable into rows then columns.
void Filter(Raster& raster, int r, bool dilate) {
  const auto pass = [&](int lines, int length, auto index) {
    std::vector<int> prefix(static_cast<std::size_t>(length) + 1);
    std::vector<std::uint8_t> line(static_cast<std::size_t>(length));
    for (int l = 0; l < lines; ++l) {
      for (int k = 0; k < length; ++k) {
        prefix[static_cast<std::size_t>(k) + 1] = prefix[static_cast<std::size_t>(k)] + raster.cells[index(l, k)];
      }
      for (int k = 0; k < length; ++k) {
        const int from = std::max(0, k - r);
        const int to = std::min(length, k + r + 1);
        const int filled = prefix[static_cast<std::size_t>(to)] - prefix[static_cast<std::size_t>(from)];
        // Outside the raster counts as empty, so erosion clears the border band (the margin keeps it empty anyway).
        line[static_cast<std::size_t>(k)] = dilate ? filled > 0 : filled == 2 * r + 1;
      }
      for (int k = 0; k < length; ++k) raster.cells[index(l, k)] = line[static_cast<std::size_t>(k)];
    }
  };
  pass(raster.height, raster.width, [&](int j, int i) { return raster.Index(i, j); });
  pass(raster.width, raster.height, [&](int i, int j) { return raster.Index(i, j); });
}

// 4-connected patches of filled cells: a label per cell (0 = empty) and each patch's cell count.
std::vector<std::size_t> LabelPatches(const Raster& raster, std::vector<std::uint32_t>& labels) {
  labels.assign(raster.cells.size(), 0);
  std::vector<std::size_t> sizes{0};
  std::vector<std::pair<int, int>> stack;
  for (int j = 0; j < raster.height; ++j) {
    for (int i = 0; i < raster.width; ++i) {
      if (!raster.Filled(i, j) || labels[raster.Index(i, j)] != 0) continue;
      const auto label = static_cast<std::uint32_t>(sizes.size());
      sizes.push_back(0);
      stack.push_back({i, j});
      labels[raster.Index(i, j)] = label;
      while (!stack.empty()) {
        const auto [ci, cj] = stack.back();
        stack.pop_back();
        ++sizes.back();
        for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int ni = ci + di;
          const int nj = cj + dj;
          if (raster.Filled(ni, nj) && labels[raster.Index(ni, nj)] == 0) {
            labels[raster.Index(ni, nj)] = label;
            stack.push_back({ni, nj});
          }
        }
      }
    }
  }
  return sizes;
}

// A directed cell edge with the patch on its left; direction 0 = +u, 1 = +v, 2 = −u, 3 = −v.
struct Edge {
  int i = 0;
  int j = 0;
  int direction = 0;
  std::size_t cell = 0;  // the patch's cell the edge bounds
};

constexpr int kStepI[4] = {1, 0, -1, 0};
constexpr int kStepJ[4] = {0, 1, 0, -1};

// Where a cell edge of the boundary really lies: at the cell's outermost point across it (sub-cell), or at the cell's
// side for a cell the closing filled. Edges along u (directions 0, 2) give a v, edges along v a u. The edge moves in
// by less than half a cell, so a cell's opposite edges, and the corner of a reflex turn and the far edges of the cell
// it cuts across, never cross: the ring stays simple.
double EdgeCoordinate(const Raster& raster, const Edge& edge) {
  constexpr double kMostInset = 0.45;  // of a cell
  const int i = static_cast<int>(edge.cell % static_cast<std::size_t>(raster.width));
  const int j = static_cast<int>(edge.cell / static_cast<std::size_t>(raster.width));
  const Eigen::Vector2d low = raster.origin + raster.cell_m * Eigen::Vector2d(i, j);
  const Eigen::Vector2d high = low + Eigen::Vector2d::Constant(raster.cell_m);
  const double most = kMostInset * raster.cell_m;
  if (raster.measured[edge.cell] == 0) {
    return edge.direction == 0 ? low.y() : edge.direction == 1 ? high.x() : edge.direction == 2 ? high.y() : low.x();
  }
  const Eigen::Vector4d extreme =
      raster.extremes[edge.cell].cast<double>() + Eigen::Vector4d(low.x(), low.x(), low.y(), low.y());
  switch (edge.direction) {
    case 0:
      return std::min(extreme[2], low.y() + most);  // bottom side
    case 1:
      return std::max(extreme[1], high.x() - most);  // right side
    case 2:
      return std::max(extreme[3], high.y() - most);  // top side
    default:
      return std::min(extreme[0], low.x() + most);  // left side
  }
}

// The ring of a closed sequence of cell edges, each moved to its EdgeCoordinate: a corner where the direction turns,
// a step where two cells along a straight run end at different depths, nothing where they agree.
std::vector<Eigen::Vector2d> RefinedRing(const Raster& raster, const std::vector<Edge>& edges,
                                         const std::vector<std::size_t>& sequence) {
  std::vector<Eigen::Vector2d> ring;
  const std::size_t n = sequence.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Edge& edge = edges[sequence[k]];
    const Edge& next = edges[sequence[(k + 1) % n]];
    const double here = EdgeCoordinate(raster, edge);
    const double there = EdgeCoordinate(raster, next);
    const bool along_u = edge.direction % 2 == 0;
    if (edge.direction != next.direction) {
      ring.push_back(along_u ? Eigen::Vector2d(there, here) : Eigen::Vector2d(here, there));
    } else if (here != there) {
      const double end = along_u ? raster.origin.x() + raster.cell_m * (edge.i + kStepI[edge.direction])
                                 : raster.origin.y() + raster.cell_m * (edge.j + kStepJ[edge.direction]);
      ring.push_back(along_u ? Eigen::Vector2d(end, here) : Eigen::Vector2d(here, end));
      ring.push_back(along_u ? Eigen::Vector2d(end, there) : Eigen::Vector2d(there, end));
    }
  }
  // Steps and corners can coincide or line up: drop repeated and collinear (same u or same v) vertexes.
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    std::vector<Eigen::Vector2d> kept;
    const std::size_t m = ring.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Eigen::Vector2d& previous = kept.empty() ? ring[(k + m - 1) % m] : kept.back();
      const Eigen::Vector2d& next = ring[(k + 1) % m];
      const Eigen::Vector2d& vertex = ring[k];
      const bool repeated = vertex == previous;
      const bool collinear = (previous.x() == vertex.x() && vertex.x() == next.x()) ||
                             (previous.y() == vertex.y() && vertex.y() == next.y());
      if (repeated || collinear) {
        changed = true;
        continue;
      }
      kept.push_back(vertex);
    }
    ring = std::move(kept);
  }
  return ring;
}

// The patch's boundary rings at sub-cell precision: the outer one counter-clockwise, holes clockwise. Where two cells
// of the patch touch only at a corner the trace turns left, keeping the patch 4-connected and its rings simple.
std::vector<std::vector<Eigen::Vector2d>> TraceRings(const Raster& raster, const std::vector<std::uint32_t>& labels,
                                                     std::uint32_t label, const std::vector<std::size_t>& patch_cells) {
  std::vector<Edge> edges;
  const auto in_patch = [&](int i, int j) { return raster.Filled(i, j) && labels[raster.Index(i, j)] == label; };
  for (const std::size_t index : patch_cells) {
    const int i = static_cast<int>(index % static_cast<std::size_t>(raster.width));
    const int j = static_cast<int>(index / static_cast<std::size_t>(raster.width));
    if (!in_patch(i, j - 1)) edges.push_back({i, j, 0, index});
    if (!in_patch(i + 1, j)) edges.push_back({i + 1, j, 1, index});
    if (!in_patch(i, j + 1)) edges.push_back({i + 1, j + 1, 2, index});
    if (!in_patch(i - 1, j)) edges.push_back({i, j + 1, 3, index});
  }
  const auto key = [&](int i, int j, int direction) {
    return (static_cast<std::uint64_t>(j) * static_cast<std::uint64_t>(raster.width + 1) +
            static_cast<std::uint64_t>(i)) *
               4u +
           static_cast<std::uint64_t>(direction);
  };
  std::unordered_map<std::uint64_t, std::size_t> by_start;
  by_start.reserve(edges.size() * 2);
  for (std::size_t e = 0; e < edges.size(); ++e) by_start[key(edges[e].i, edges[e].j, edges[e].direction)] = e;
  std::vector<bool> used(edges.size(), false);
  std::vector<std::vector<Eigen::Vector2d>> rings;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    std::vector<std::size_t> sequence;
    std::size_t current = start;
    while (!used[current]) {
      used[current] = true;
      sequence.push_back(current);
      const Edge& edge = edges[current];
      const int end_i = edge.i + kStepI[edge.direction];
      const int end_j = edge.j + kStepJ[edge.direction];
      for (const int turn : {1, 0, 3}) {
        const auto found = by_start.find(key(end_i, end_j, (edge.direction + turn) % 4));
        if (found != by_start.end()) {
          current = found->second;
          break;
        }
      }
    }
    auto ring = RefinedRing(raster, edges, sequence);
    if (ring.size() >= 3) rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace

std::vector<Polygon2> ConcaveHull(const std::vector<Eigen::Vector2d>& points, const ConcaveHullSettings& settings) {
  std::vector<Polygon2> polygons;
  if (points.empty() || !(settings.cell_m > 0.0)) return polygons;
  // Gaps up to 2r cells (at most closing_gap_m) close.
  const int r = std::max(0, static_cast<int>(std::floor(settings.closing_gap_m / (2.0 * settings.cell_m) + 1e-9)));
  // Parts up to 2·opening cells wide go.
  const int opening = std::max(0, static_cast<int>(std::floor(settings.min_width_m / (2.0 * settings.cell_m) + 1e-9)));
  Raster raster = BinPoints(points, settings.cell_m, std::max(r, opening) + 1);
  if (r > 0) {
    Filter(raster, r, true);
    Filter(raster, r, false);
  }
  if (opening > 0) {
    Filter(raster, opening, false);
    Filter(raster, opening, true);
  }
  std::vector<std::uint32_t> labels;
  const std::vector<std::size_t> sizes = LabelPatches(raster, labels);
  const double cell_area_m2 = settings.cell_m * settings.cell_m;
  std::vector<std::vector<std::size_t>> patch_cells(sizes.size());
  for (std::size_t index = 0; index < labels.size(); ++index) {
    const std::uint32_t label = labels[index];
    if (label != 0 && static_cast<double>(sizes[label]) * cell_area_m2 >= settings.min_area_m2) {
      patch_cells[label].push_back(index);
    }
  }
  for (std::uint32_t label = 1; label < sizes.size(); ++label) {
    if (patch_cells[label].empty()) continue;
    auto rings = TraceRings(raster, labels, label, patch_cells[label]);
    Polygon2 polygon;
    double outer_area = 0.0;
    for (auto& ring : rings) {
      const double area = SignedArea(ring);
      if (area > outer_area) {
        if (!polygon.outline.empty()) polygon.holes.push_back(std::move(polygon.outline));
        polygon.outline = std::move(ring);
        outer_area = area;
      } else {
        polygon.holes.push_back(std::move(ring));
      }
    }
    if (!polygon.outline.empty()) polygons.push_back(std::move(polygon));
  }
  std::stable_sort(polygons.begin(), polygons.end(),
                   [](const Polygon2& a, const Polygon2& b) { return Area(a) > Area(b); });
  return polygons;
}

}  // namespace vantage::thermal_model
