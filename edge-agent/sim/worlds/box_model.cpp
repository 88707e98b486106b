#include "sim/worlds/box_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace vantage::sim {
namespace {

// Coordinates are snapped to a micrometre, so boxes meant to touch share one grid plane despite rounding.
double Snap(double value) { return std::round(value * 1e6) / 1e6; }

// The boxes' coordinates split space into cells; each cell holds the last step covering it (-1: none, empty).
struct CellGrid {
  std::array<std::vector<double>, 3> coords;
  std::array<int, 3> cells{0, 0, 0};
  std::vector<std::int32_t> step;

  std::size_t Index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * cells[1] + static_cast<std::size_t>(y)) * cells[0] +
           static_cast<std::size_t>(x);
  }
  int CoordIndex(int axis, double value) const {
    const auto& c = coords[axis];
    return static_cast<int>(std::lower_bound(c.begin(), c.end(), Snap(value)) - c.begin());
  }
};

CellGrid BuildGrid(const std::vector<BoxStep>& steps) {
  CellGrid grid;
  for (const BoxStep& box : steps) {
    for (int axis = 0; axis < 3; ++axis) {
      grid.coords[axis].push_back(Snap(box.min[axis]));
      grid.coords[axis].push_back(Snap(box.max[axis]));
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    auto& c = grid.coords[axis];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    grid.cells[axis] = std::max(0, static_cast<int>(c.size()) - 1);
  }
  grid.step.assign(static_cast<std::size_t>(grid.cells[0]) * grid.cells[1] * grid.cells[2], -1);
  for (std::size_t s = 0; s < steps.size(); ++s) {
    std::array<int, 3> lo{}, hi{};
    bool empty_box = false;
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = grid.CoordIndex(axis, steps[s].min[axis]);
      hi[axis] = grid.CoordIndex(axis, steps[s].max[axis]);
      empty_box = empty_box || hi[axis] <= lo[axis];
    }
    if (empty_box) continue;
    for (int z = lo[2]; z < hi[2]; ++z) {
      for (int y = lo[1]; y < hi[1]; ++y) {
        for (int x = lo[0]; x < hi[0]; ++x) grid.step[grid.Index(x, y, z)] = static_cast<std::int32_t>(s);
      }
    }
  }
  return grid;
}

}  // namespace

BoxModelSurface MeshBoxModel(const std::vector<BoxStep>& steps) {
  const CellGrid grid = BuildGrid(steps);
  auto solid_step = [&](const std::array<int, 3>& cell) -> std::int32_t {
    const std::int32_t s = grid.step[grid.Index(cell[0], cell[1], cell[2])];
    return s >= 0 && steps[static_cast<std::size_t>(s)].solid ? s : -1;
  };
  BoxModelSurface surface;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const int nb = grid.cells[b], nc = grid.cells[c];
    // Per face of a plane: 0 none, else 2 (step + 1) + (1 when the exposed side looks towards +a).
    std::vector<std::int64_t> face(static_cast<std::size_t>(nb) * nc);
    std::vector<std::uint8_t> done(face.size());
    for (int k = 1; k < grid.cells[a]; ++k) {
      for (int v = 0; v < nc; ++v) {
        for (int u = 0; u < nb; ++u) {
          std::array<int, 3> below{}, above{};
          below[a] = k - 1;
          above[a] = k;
          below[b] = above[b] = u;
          below[c] = above[c] = v;
          const std::int32_t s_below = solid_step(below), s_above = solid_step(above);
          std::int64_t value = 0;
          if (s_below >= 0 && s_above < 0) value = 2 * (static_cast<std::int64_t>(s_below) + 1) + 1;
          if (s_below < 0 && s_above >= 0) value = 2 * (static_cast<std::int64_t>(s_above) + 1);
          face[static_cast<std::size_t>(v) * nb + u] = value;
        }
      }
      std::fill(done.begin(), done.end(), 0);
      auto at = [&](int u, int v) { return static_cast<std::size_t>(v) * nb + u; };
      for (int v0 = 0; v0 < nc; ++v0) {
        for (int u0 = 0; u0 < nb; ++u0) {
          const std::int64_t value = face[at(u0, v0)];
          if (value == 0 || done[at(u0, v0)]) continue;
          // Greedy rectangle: as wide as the run along u, then as tall as rows that repeat the run.
          int u1 = u0 + 1;
          while (u1 < nb && face[at(u1, v0)] == value && !done[at(u1, v0)]) ++u1;
          int v1 = v0 + 1;
          for (; v1 < nc; ++v1) {
            bool row_matches = true;
            for (int u = u0; u < u1 && row_matches; ++u) row_matches = face[at(u, v1)] == value && !done[at(u, v1)];
            if (!row_matches) break;
          }
          for (int v = v0; v < v1; ++v) {
            for (int u = u0; u < u1; ++u) done[at(u, v)] = 1;
          }
          const auto step_index = static_cast<std::uint32_t>(value / 2 - 1);
          Eigen::Vector3d corner, du = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
          corner[a] = grid.coords[a][k];
          corner[b] = grid.coords[b][u0];
          corner[c] = grid.coords[c][v0];
          du[b] = grid.coords[b][u1] - grid.coords[b][u0];
          dv[c] = grid.coords[c][v1] - grid.coords[c][v0];
          // e_b × e_c = e_a, so (du, dv) faces +a.
          const SurfaceClass surface_class = steps[step_index].surface_class;
          if (value % 2 == 1) {
            AddQuad(surface.mesh, corner, du, dv, surface_class);
          } else {
            AddQuad(surface.mesh, corner, dv, du, surface_class);
          }
          surface.triangle_step.insert(surface.triangle_step.end(), 2, step_index);
        }
      }
    }
  }
  return surface;
}

FloorGrid FloorOfBoxModel(const std::vector<BoxStep>& steps, double resolution_m, double clearance_height_m) {
  const CellGrid grid = BuildGrid(steps);
  if (grid.cells[0] == 0 || grid.cells[1] == 0) return FloorGrid{};
  FloorGrid floor = FloorGrid::Blocked(grid.coords[0].front(), grid.coords[1].front(), grid.coords[0].back(),
                                       grid.coords[1].back(), resolution_m);
  const auto& zs = grid.coords[2];
  const auto ground = std::lower_bound(zs.begin(), zs.end(), 0.0);
  if (ground == zs.end() || *ground != 0.0 || ground == zs.begin()) return floor;
  const int ground_cell = static_cast<int>(ground - zs.begin());
  auto is_solid = [&](int x, int y, int z) {
    const std::int32_t s = grid.step[grid.Index(x, y, z)];
    return s >= 0 && steps[static_cast<std::size_t>(s)].solid;
  };
  // Free columns of the cell grid, then the raster samples them at its cell centres.
  std::vector<std::uint8_t> column_free(static_cast<std::size_t>(grid.cells[0]) * grid.cells[1], 0);
  for (int y = 0; y < grid.cells[1]; ++y) {
    for (int x = 0; x < grid.cells[0]; ++x) {
      bool free = is_solid(x, y, ground_cell - 1);
      for (int z = ground_cell; free && z < grid.cells[2] && zs[z] < clearance_height_m; ++z) free = !is_solid(x, y, z);
      column_free[static_cast<std::size_t>(y) * grid.cells[0] + x] = free ? 1 : 0;
    }
  }
  auto cell_of = [&](int axis, double value) {
    const auto& c = grid.coords[axis];
    return static_cast<int>(std::upper_bound(c.begin(), c.end(), value) - c.begin()) - 1;
  };
  for (int j = 0; j < floor.height; ++j) {
    const int y = cell_of(1, floor.origin_y_m + (j + 0.5) * resolution_m);
    if (y < 0 || y >= grid.cells[1]) continue;
    for (int i = 0; i < floor.width; ++i) {
      const int x = cell_of(0, floor.origin_x_m + (i + 0.5) * resolution_m);
      if (x < 0 || x >= grid.cells[0]) continue;
      floor.free[static_cast<std::size_t>(j) * floor.width + i] =
          column_free[static_cast<std::size_t>(y) * grid.cells[0] + x];
    }
  }
  return floor;
}

}  // namespace vantage::sim
