#include "vantage/thermal_model/douglas_peucker.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {

namespace {

double DistanceToSegment(const Eigen::Vector2d& point, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return (point - a).norm();
  const double t = std::clamp((point - a).dot(ab) / length2, 0.0, 1.0);
  return (point - (a + t * ab)).norm();
}

// The ring's vertexes first..last (indices taken modulo n, last > first) farther than tolerance from the chord.
void SimplifyChain(const std::vector<Eigen::Vector2d>& ring, std::size_t first, std::size_t last, double tolerance_m,
                   std::vector<bool>& keep) {
  const std::size_t n = ring.size();
  if (last <= first + 1) return;
  double farthest = -1.0;
  std::size_t farthest_index = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double distance = DistanceToSegment(ring[i % n], ring[first % n], ring[last % n]);
    if (distance > farthest) {
      farthest = distance;
      farthest_index = i;
    }
  }
  if (farthest <= tolerance_m) return;
  keep[farthest_index % n] = true;
  SimplifyChain(ring, first, farthest_index, tolerance_m, keep);
  SimplifyChain(ring, farthest_index, last, tolerance_m, keep);
}

std::size_t FarthestFrom(const std::vector<Eigen::Vector2d>& ring, const Eigen::Vector2d& from) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < ring.size(); ++i) {
    if ((ring[i] - from).squaredNorm() > (ring[best] - from).squaredNorm()) best = i;
  }
  return best;
}

// The largest distance of an original vertex strictly between kept vertexes `from` and `to` (ring order) from their
// chord; stops early once it exceeds `limit`.
double ChordDeviation(const std::vector<Eigen::Vector2d>& ring, std::size_t from, std::size_t to,
                      double limit = INFINITY) {
  const std::size_t n = ring.size();
  double deviation = 0.0;
  for (std::size_t i = (from + 1) % n; i != to && deviation <= limit; i = (i + 1) % n) {
    deviation = std::max(deviation, DistanceToSegment(ring[i], ring[from], ring[to]));
  }
  return deviation;
}

// The larger deviation of the two chords from `previous` over `vertex` to `next`.
double TwoChordDeviation(const std::vector<Eigen::Vector2d>& ring, std::size_t previous, std::size_t vertex,
                         std::size_t next, double limit = INFINITY) {
  const double first = ChordDeviation(ring, previous, vertex, limit);
  return first > limit ? first : std::max(first, ChordDeviation(ring, vertex, next, limit));
}

// The ring vertex in first..last (ring order) that the two chords from `from` and to `to` through it fit best.
std::size_t BestFitBetween(const std::vector<Eigen::Vector2d>& ring, std::size_t from, std::size_t first,
                           std::size_t last, std::size_t to, double* deviation) {
  const std::size_t n = ring.size();
  std::size_t best = first;
  *deviation = INFINITY;
  for (std::size_t j = first;; j = (j + 1) % n) {
    const double candidate = TwoChordDeviation(ring, from, j, to, *deviation);
    if (candidate < *deviation) {
      *deviation = candidate;
      best = j;
    }
    if (j == last) break;
  }
  return best;
}

void SlideToBestFit(const std::vector<Eigen::Vector2d>& ring, std::vector<std::size_t>& kept) {
  const std::size_t m = kept.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t previous = kept[(k + m - 1) % m];
    const std::size_t next = kept[(k + 1) % m];
    if ((previous + 1) % ring.size() == next) continue;
    double deviation = 0.0;
    const std::size_t best = BestFitBetween(ring, previous, (previous + 1) % ring.size(),
                                            (next + ring.size() - 1) % ring.size(), next, &deviation);
    if (deviation < TwoChordDeviation(ring, previous, kept[k], next)) kept[k] = best;
  }
  std::sort(kept.begin(), kept.end());  // still the ring's cyclic order, from its lowest index
}

void DropCovered(const std::vector<Eigen::Vector2d>& ring, double tolerance_m, std::vector<std::size_t>& kept) {
  while (kept.size() > 3) {
    double best_deviation = INFINITY;
    std::size_t best = kept.size();
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const double deviation =
          ChordDeviation(ring, kept[(k + kept.size() - 1) % kept.size()], kept[(k + 1) % kept.size()]);
      if (deviation < best_deviation) {
        best_deviation = deviation;
        best = k;
      }
    }
    if (best_deviation > tolerance_m) return;
    kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(best));
  }
}

// Two neighbours k, k+1 that one vertex between their outer neighbours can replace within the tolerance; true when
// it replaced a pair.
bool MergeCornerPair(const std::vector<Eigen::Vector2d>& ring, double tolerance_m, std::vector<std::size_t>& kept) {
  const std::size_t m = kept.size();
  if (m <= 3) return false;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t previous = kept[(k + m - 1) % m];
    const std::size_t next = kept[(k + 2) % m];
    double deviation = 0.0;
    const std::size_t best = BestFitBetween(ring, previous, kept[k], kept[(k + 1) % m], next, &deviation);
    if (deviation <= tolerance_m) {
      kept[k] = best;
      kept.erase(kept.begin() + static_cast<std::ptrdiff_t>((k + 1) % m));
      std::sort(kept.begin(), kept.end());
      return true;
    }
  }
  return false;
}

std::vector<Eigen::Vector2d> Pick(const std::vector<Eigen::Vector2d>& ring, const std::vector<std::size_t>& indices) {
  std::vector<Eigen::Vector2d> picked;
  picked.reserve(indices.size());
  for (const std::size_t i : indices) picked.push_back(ring[i]);
  return picked;
}

// The kept vertexes' indices, in ring order; every index when the ring cannot be simplified.
std::vector<std::size_t> SimplifiedIndices(const std::vector<Eigen::Vector2d>& ring, double tolerance_m) {
  const std::size_t n = ring.size();
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  if (n <= 3) return all;
  // Two anchors far apart: for a convex-ish ring both are corners, so no anchor is left standing on a straight edge.
  const std::size_t anchor_a = FarthestFrom(ring, ring[0]);
  const std::size_t anchor_b = FarthestFrom(ring, ring[anchor_a]);
  if (anchor_a == anchor_b) return all;
  const std::size_t low = std::min(anchor_a, anchor_b);
  const std::size_t high = std::max(anchor_a, anchor_b);
  std::vector<bool> keep(n, false);
  keep[low] = keep[high] = true;
  SimplifyChain(ring, low, high, tolerance_m, keep);
  SimplifyChain(ring, high, low + n, tolerance_m, keep);

  // Douglas–Peucker splits a run parallel to its chord at whichever vertex the noise lifted most and keeps its
  // anchors wherever they fell, so on a noisy staircase it leaves vertexes beside corners and on straight runs. Three
  // passes that keep the tolerance tidy that up: slide each vertex to the one its chords fit best, drop vertexes
  // whose neighbours' chord covers them (least deviation first), and replace two neighbours cutting a corner
  // by the corner.
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) kept.push_back(i);
  }
  SlideToBestFit(ring, kept);
  for (bool changed = true; changed;) {
    DropCovered(ring, tolerance_m, kept);
    changed = MergeCornerPair(ring, tolerance_m, kept);
  }
  // Fewer than three (a sliver): add the vertex farthest from the chord between the two.
  if (kept.size() < 3) {
    std::size_t farthest_index = 0;
    double farthest = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double distance = DistanceToSegment(ring[i], ring[kept[0]], ring[kept.back()]);
      if (distance > farthest && i != kept[0] && i != kept.back()) {
        farthest = distance;
        farthest_index = i;
      }
    }
    kept.push_back(farthest_index);
    std::sort(kept.begin(), kept.end());
  }
  // A simplification that flipped or flattened the ring is no simplification of it.
  if (SignedArea(Pick(ring, kept)) * SignedArea(ring) <= 0.0) return all;
  return kept;
}

// Whether segments pq and ab cross, overlap, or one ends inside the other (sharing an endpoint does not count).
bool SegmentsMeet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b) {
  if (p == a || p == b || q == a || q == b) return false;
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto within = [](const Eigen::Vector2d& s, const Eigen::Vector2d& t, const Eigen::Vector2d& x) {
    return (x - s).dot(t - s) > 0.0 && (x - t).dot(s - t) > 0.0;
  };
  return (d1 == 0 && within(p, q, a)) || (d2 == 0 && within(p, q, b)) || (d3 == 0 && within(a, b, p)) ||
         (d4 == 0 && within(a, b, q));
}

// Douglas–Peucker keeps each ring within the tolerance but not apart from itself and the polygon's other rings: a
// narrow neck or a hole near the outline can come out crossed, which no triangulation survives. Each edge of a
// crossing gets back the dropped vertex farthest from it until nothing crosses (at worst the input rings).
void RepairCrossings(const std::vector<const std::vector<Eigen::Vector2d>*>& rings,
                     std::vector<std::vector<std::size_t>>& kept) {
  for (bool repaired = true; repaired;) {
    repaired = false;
    struct Segment {
      std::size_t ring, k;
      Eigen::Vector2d a, b;
    };
    std::vector<Segment> segments;
    for (std::size_t r = 0; r < rings.size(); ++r) {
      for (std::size_t k = 0; k < kept[r].size(); ++k) {
        segments.push_back({r, k, (*rings[r])[kept[r][k]], (*rings[r])[kept[r][(k + 1) % kept[r].size()]]});
      }
    }
    std::vector<std::vector<std::size_t>> crossed(rings.size());
    for (std::size_t i = 0; i < segments.size(); ++i) {
      for (std::size_t j = i + 1; j < segments.size(); ++j) {
        if (SegmentsMeet(segments[i].a, segments[i].b, segments[j].a, segments[j].b)) {
          crossed[segments[i].ring].push_back(segments[i].k);
          crossed[segments[j].ring].push_back(segments[j].k);
        }
      }
    }
    for (std::size_t r = 0; r < rings.size(); ++r) {
      const std::vector<Eigen::Vector2d>& ring = *rings[r];
      std::sort(crossed[r].begin(), crossed[r].end());
      crossed[r].erase(std::unique(crossed[r].begin(), crossed[r].end()), crossed[r].end());
      std::vector<std::size_t> added;
      for (const std::size_t k : crossed[r]) {
        const std::size_t from = kept[r][k];
        const std::size_t to = kept[r][(k + 1) % kept[r].size()];
        double farthest = -1.0;
        std::size_t farthest_index = from;
        for (std::size_t i = (from + 1) % ring.size(); i != to; i = (i + 1) % ring.size()) {
          const double distance = DistanceToSegment(ring[i], ring[from], ring[to]);
          if (distance > farthest) {
            farthest = distance;
            farthest_index = i;
          }
        }
        if (farthest >= 0.0) added.push_back(farthest_index);
      }
      if (added.empty()) continue;
      kept[r].insert(kept[r].end(), added.begin(), added.end());
      std::sort(kept[r].begin(), kept[r].end());  // still the ring's cyclic order, from its lowest index
      repaired = true;
    }
  }
}

}  // namespace

std::vector<Eigen::Vector2d> SimplifyRing(const std::vector<Eigen::Vector2d>& ring, double tolerance_m) {
  std::vector<std::vector<std::size_t>> kept{SimplifiedIndices(ring, tolerance_m)};
  RepairCrossings({&ring}, kept);
  return Pick(ring, kept[0]);
}

Polygon2 SimplifyPolygon(const Polygon2& polygon, double tolerance_m) {
  std::vector<const std::vector<Eigen::Vector2d>*> rings{&polygon.outline};
  for (const auto& hole : polygon.holes) {
    if (hole.size() >= 3) rings.push_back(&hole);
  }
  std::vector<std::vector<std::size_t>> kept;
  for (const auto* ring : rings) kept.push_back(SimplifiedIndices(*ring, tolerance_m));
  RepairCrossings(rings, kept);
  Polygon2 simplified;
  simplified.outline = Pick(polygon.outline, kept[0]);
  for (std::size_t r = 1; r < rings.size(); ++r) simplified.holes.push_back(Pick(*rings[r], kept[r]));
  return simplified;
}

}  // namespace vantage::thermal_model
