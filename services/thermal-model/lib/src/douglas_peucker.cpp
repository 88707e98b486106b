#include "vantage/thermal_model/douglas_peucker.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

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

}  // namespace

std::vector<Eigen::Vector2d> SimplifyRing(const std::vector<Eigen::Vector2d>& ring, double tolerance_m) {
  const std::size_t n = ring.size();
  if (n <= 3) return ring;
  // Two anchors far apart: for a convex-ish ring both are corners, so no anchor is left standing on a straight edge.
  const std::size_t anchor_a = FarthestFrom(ring, ring[0]);
  const std::size_t anchor_b = FarthestFrom(ring, ring[anchor_a]);
  if (anchor_a == anchor_b) return ring;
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
  std::vector<Eigen::Vector2d> simplified;
  simplified.reserve(kept.size());
  for (const std::size_t i : kept) simplified.push_back(ring[i]);
  // A simplification that flipped or flattened the ring is no simplification of it.
  if (SignedArea(simplified) * SignedArea(ring) <= 0.0) return ring;
  return simplified;
}

Polygon2 SimplifyPolygon(const Polygon2& polygon, double tolerance_m) {
  Polygon2 simplified;
  simplified.outline = SimplifyRing(polygon.outline, tolerance_m);
  for (const auto& hole : polygon.holes) {
    if (hole.size() < 3) continue;
    auto ring = SimplifyRing(hole, tolerance_m);
    if (ring.size() >= 3) simplified.holes.push_back(std::move(ring));
  }
  return simplified;
}

}  // namespace vantage::thermal_model
