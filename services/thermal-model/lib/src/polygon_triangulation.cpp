#include <algorithm>
#include <cmath>
#include <cstddef>
#include <list>
#include <utility>

#include <Eigen/Geometry>

#include "vantage/thermal_model/polygon_measures.hpp"

// Ear clipping (Meisters' two-ears theorem) on one ring: each hole is first joined to the outer ring by a bridge, a
// pair of coincident edges to its nearest vertex that the segment sees, which makes the polygon with holes one
// weakly simple ring.
namespace vantage::thermal_model {

namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether the open segments pq and ab cross or overlap (touching at a shared endpoint does not count).
bool SegmentsIntersect(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  if (p == a || p == b || q == a || q == b) return false;
  const double d1 = Cross(q - p, a - p);
  const double d2 = Cross(q - p, b - p);
  const double d3 = Cross(b - a, p - a);
  const double d4 = Cross(b - a, q - a);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto on_segment = [](const Eigen::Vector2d& s, const Eigen::Vector2d& t, const Eigen::Vector2d& x) {
    return x.x() >= std::min(s.x(), t.x()) && x.x() <= std::max(s.x(), t.x()) && x.y() >= std::min(s.y(), t.y()) &&
           x.y() <= std::max(s.y(), t.y());
  };
  return (d1 == 0 && on_segment(p, q, a)) || (d2 == 0 && on_segment(p, q, b)) || (d3 == 0 && on_segment(a, b, p)) ||
         (d4 == 0 && on_segment(a, b, q));
}

// Whether direction d from vertex p points into the interior of a counter-clockwise ring at p (previous a, next b).
bool IntoInterior(const Eigen::Vector2d& a, const Eigen::Vector2d& p, const Eigen::Vector2d& b,
                  const Eigen::Vector2d& d) {
  const Eigen::Vector2d to_next = b - p;
  const Eigen::Vector2d to_previous = a - p;
  if (Cross(to_next, to_previous) >= 0) return Cross(to_next, d) > 0 && Cross(d, to_previous) > 0;
  return !(Cross(to_previous, d) >= 0 && Cross(d, to_next) >= 0);
}

bool InTriangle(const Eigen::Vector2d& x, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  return Cross(b - a, x - a) >= 0 && Cross(c - b, x - b) >= 0 && Cross(a - c, x - c) >= 0;
}

struct Rings {
  std::vector<Eigen::Vector2d> positions;         // every vertex, outline then holes
  std::vector<std::uint32_t> merged;              // the outline (ccw) with the holes bridged in so far
  std::vector<std::vector<std::uint32_t>> holes;  // the holes (cw) still to bridge
};

// Every edge of the merged ring and of the holes not yet bridged.
template <typename Visit>
bool AnyEdge(const Rings& rings, Visit&& visit) {
  const auto ring_edges = [&](const std::vector<std::uint32_t>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      if (visit(rings.positions[ring[i]], rings.positions[ring[(i + 1) % ring.size()]])) return true;
    }
    return false;
  };
  if (ring_edges(rings.merged)) return true;
  for (const auto& hole : rings.holes) {
    if (ring_edges(hole)) return true;
  }
  return false;
}

// Joins hole `which` to the merged ring by its shortest bridge that crosses no edge and leaves the merged vertex
// into the interior. Returns false when no bridge exists (a hole outside the outline), leaving the hole out.
bool BridgeHole(Rings& rings, std::size_t which) {
  const std::vector<std::uint32_t> hole = rings.holes[which];
  std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> candidates;  // (distance², (merged at, hole at))
  for (std::size_t m = 0; m < rings.merged.size(); ++m) {
    for (std::size_t h = 0; h < hole.size(); ++h) {
      const double distance2 = (rings.positions[rings.merged[m]] - rings.positions[hole[h]]).squaredNorm();
      candidates.push_back({distance2, {m, h}});
    }
  }
  std::sort(candidates.begin(), candidates.end());
  const std::size_t n = rings.merged.size();
  for (const auto& [distance2, at] : candidates) {
    const auto [m, h] = at;
    const Eigen::Vector2d& p = rings.positions[rings.merged[m]];
    const Eigen::Vector2d& q = rings.positions[hole[h]];
    if (!IntoInterior(rings.positions[rings.merged[(m + n - 1) % n]], p, rings.positions[rings.merged[(m + 1) % n]],
                      q - p)) {
      continue;
    }
    if (AnyEdge(rings,
                [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return SegmentsIntersect(p, q, a, b); })) {
      continue;
    }
    std::vector<std::uint32_t> merged(rings.merged.begin(), rings.merged.begin() + static_cast<std::ptrdiff_t>(m) + 1);
    for (std::size_t k = 0; k <= hole.size(); ++k) merged.push_back(hole[(h + k) % hole.size()]);
    merged.insert(merged.end(), rings.merged.begin() + static_cast<std::ptrdiff_t>(m), rings.merged.end());
    rings.merged = std::move(merged);
    rings.holes.erase(rings.holes.begin() + static_cast<std::ptrdiff_t>(which));
    return true;
  }
  rings.holes.erase(rings.holes.begin() + static_cast<std::ptrdiff_t>(which));
  return false;
}

void ClipEars(const std::vector<Eigen::Vector2d>& positions, const std::vector<std::uint32_t>& ring, double epsilon,
              std::vector<std::uint32_t>& triangles) {
  std::list<std::uint32_t> remaining(ring.begin(), ring.end());
  const auto next_of = [&](std::list<std::uint32_t>::iterator it) {
    return ++it == remaining.end() ? remaining.begin() : it;
  };
  const auto previous_of = [&](std::list<std::uint32_t>::iterator it) {
    return it == remaining.begin() ? std::prev(remaining.end()) : std::prev(it);
  };
  auto it = remaining.begin();
  std::size_t since_clip = 0;
  while (remaining.size() > 3) {
    const auto previous = previous_of(it);
    const auto next = next_of(it);
    const Eigen::Vector2d& a = positions[*previous];
    const Eigen::Vector2d& b = positions[*it];
    const Eigen::Vector2d& c = positions[*next];
    const double turn = Cross(b - a, c - b);
    bool ear = turn > epsilon;
    if (ear) {
      for (const std::uint32_t other : remaining) {
        const Eigen::Vector2d& x = positions[other];
        if (x == a || x == b || x == c) continue;
        if (InTriangle(x, a, b, c)) {
          ear = false;
          break;
        }
      }
    }
    // A vertex on a straight run (or a bridge's doubled-back tip) bounds no area: drop it without a triangle.
    const bool flat = std::abs(turn) <= epsilon && (a == c || (a - b).dot(c - b) <= 0.0);
    // No ear in a full round (rounding): clip the most convex vertex so the loop ends.
    const bool forced = since_clip > remaining.size() && turn > 0;
    if (ear || forced) triangles.insert(triangles.end(), {*previous, *it, *next});
    if (ear || flat || forced || since_clip > 2 * remaining.size()) {
      it = remaining.erase(it);
      if (it == remaining.end()) it = remaining.begin();
      since_clip = 0;
      continue;
    }
    it = next;
    ++since_clip;
  }
  if (remaining.size() == 3) {
    auto first = remaining.begin();
    const std::uint32_t a = *first++;
    const std::uint32_t b = *first++;
    const std::uint32_t c = *first;
    if (Cross(positions[b] - positions[a], positions[c] - positions[b]) > epsilon)
      triangles.insert(triangles.end(), {a, b, c});
  }
}

}  // namespace

std::vector<std::uint32_t> Triangulate(const Polygon2& polygon) {
  std::vector<std::uint32_t> triangles;
  if (polygon.outline.size() < 3) return triangles;
  Rings rings;
  rings.positions = polygon.outline;
  for (std::uint32_t i = 0; i < polygon.outline.size(); ++i) rings.merged.push_back(i);
  if (SignedArea(polygon.outline) < 0) std::reverse(rings.merged.begin(), rings.merged.end());
  for (const auto& hole : polygon.holes) {
    if (hole.size() < 3) {
      rings.positions.insert(rings.positions.end(), hole.begin(), hole.end());
      continue;
    }
    std::vector<std::uint32_t> indices;
    for (const auto& vertex : hole) {
      indices.push_back(static_cast<std::uint32_t>(rings.positions.size()));
      rings.positions.push_back(vertex);
    }
    if (SignedArea(hole) > 0) std::reverse(indices.begin(), indices.end());
    rings.holes.push_back(std::move(indices));
  }
  // Rightmost holes first, as in Eberly's construction: a hole is then never hidden behind one bridged later.
  std::sort(rings.holes.begin(), rings.holes.end(), [&](const auto& a, const auto& b) {
    const auto right = [&](const std::vector<std::uint32_t>& ring) {
      double x = -INFINITY;
      for (const auto i : ring) x = std::max(x, rings.positions[i].x());
      return x;
    };
    return right(a) > right(b);
  });
  while (!rings.holes.empty()) BridgeHole(rings, 0);

  Eigen::AlignedBox2d box;
  for (const auto& vertex : rings.positions) box.extend(vertex);
  const double epsilon = 1e-12 * std::max(box.sizes().squaredNorm(), 1e-12);
  ClipEars(rings.positions, rings.merged, epsilon, triangles);
  return triangles;
}

}  // namespace vantage::thermal_model
