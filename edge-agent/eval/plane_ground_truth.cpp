#include "eval/plane_ground_truth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "eval/coverage.hpp"
#include "sim/mesh_io/surface_sampling.hpp"
#include "vantage/thermal_model/concave_hull.hpp"
#include "vantage/thermal_model/plane_projection.hpp"

// Ground-truth planes: the mesh's triangles grouped by class into coplanar clusters, each cluster split into its
// connected regions, each region sampled and kept where the scans came within visible_distance_m of it.
namespace vantage::eval {

namespace {

struct TriangleFacts {
  std::uint32_t index = 0;
  Eigen::Vector3d normal;
  Eigen::Vector3d centroid;
  double area_m2 = 0.0;
};

thermal_model::PlaneLabel LabelOf(sim::SurfaceClass surface_class) {
  switch (surface_class) {
    case sim::SurfaceClass::kWall:
      return thermal_model::PlaneLabel::kWall;
    case sim::SurfaceClass::kFloor:
      return thermal_model::PlaneLabel::kFloor;
    case sim::SurfaceClass::kCeiling:
      return thermal_model::PlaneLabel::kCeiling;
    default:
      return thermal_model::PlaneLabel::kOther;
  }
}

// Union–find over a cluster's triangles.
struct Components {
  std::vector<std::size_t> parent;
  explicit Components(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t Find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void Join(std::size_t a, std::size_t b) { parent[Find(a)] = Find(b); }
};

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const auto point_segment = [](const Eigen::Vector2d& x, const Eigen::Vector2d& s, const Eigen::Vector2d& t) {
    const Eigen::Vector2d st = t - s;
    const double length2 = st.squaredNorm();
    const double along = length2 > 0.0 ? std::clamp((x - s).dot(st) / length2, 0.0, 1.0) : 0.0;
    return (x - (s + along * st)).norm();
  };
  const double d1 = Cross2(q - p, a - p), d2 = Cross2(q - p, b - p);
  const double d3 = Cross2(b - a, p - a), d4 = Cross2(b - a, q - a);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;
  return std::min({point_segment(p, a, b), point_segment(q, a, b), point_segment(a, p, q), point_segment(b, p, q)});
}

bool InsideTriangle(const Eigen::Vector2d& x, const std::array<Eigen::Vector2d, 3>& t) {
  const double s1 = Cross2(t[1] - t[0], x - t[0]), s2 = Cross2(t[2] - t[1], x - t[1]),
               s3 = Cross2(t[0] - t[2], x - t[2]);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

// Whether two triangles of one plane (in its 2D frame) come within `touching_m` of each other.
bool Touch(const std::array<Eigen::Vector2d, 3>& a, const std::array<Eigen::Vector2d, 3>& b, double touching_m) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (SegmentDistance(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]) <= touching_m) return true;
    }
  }
  return InsideTriangle(a[0], b) || InsideTriangle(b[0], a);
}

// Coplanar clusters of one class's triangles, largest triangle first so each cluster's plane is its largest one's.
std::vector<std::vector<TriangleFacts>> CoplanarClusters(const sim::TriangleMesh& mesh,
                                                         std::vector<TriangleFacts> triangles,
                                                         const PlaneGroundTruthSettings& settings) {
  std::stable_sort(triangles.begin(), triangles.end(),
                   [](const TriangleFacts& a, const TriangleFacts& b) { return a.area_m2 > b.area_m2; });
  const double cos_limit = std::cos(settings.coplanar_angle_deg * M_PI / 180.0);
  std::vector<std::vector<TriangleFacts>> clusters;
  for (const TriangleFacts& triangle : triangles) {
    std::vector<TriangleFacts>* home = nullptr;
    for (auto& cluster : clusters) {
      const TriangleFacts& seed = cluster.front();
      if (seed.normal.dot(triangle.normal) < cos_limit) continue;
      const double offset = seed.normal.dot(seed.centroid);
      bool on_plane = true;
      for (const std::uint32_t corner : mesh.triangles[triangle.index]) {
        on_plane = on_plane && std::abs(seed.normal.dot(mesh.vertices[corner]) - offset) <= settings.coplanar_offset_m;
      }
      if (on_plane) {
        home = &cluster;
        break;
      }
    }
    if (home != nullptr) {
      home->push_back(triangle);
    } else {
      clusters.push_back({triangle});
    }
  }
  return clusters;
}

// The connected regions of one coplanar cluster (a sweep over the triangles' extents in the plane).
std::vector<std::vector<TriangleFacts>> ConnectedRegions(const sim::TriangleMesh& mesh,
                                                         const std::vector<TriangleFacts>& cluster,
                                                         const PlaneGroundTruthSettings& settings) {
  const TriangleFacts& seed = cluster.front();
  const thermal_model::PlaneFrame frame =
      thermal_model::FrameOnPlane(seed.normal, seed.normal.dot(seed.centroid), seed.centroid);
  std::vector<std::array<Eigen::Vector2d, 3>> flat(cluster.size());
  std::vector<Eigen::AlignedBox2d> boxes(cluster.size());
  for (std::size_t t = 0; t < cluster.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d relative =
          mesh.vertices[mesh.triangles[cluster[t].index][static_cast<std::size_t>(k)]] - frame.origin;
      flat[t][static_cast<std::size_t>(k)] = {relative.dot(frame.axis_u), relative.dot(frame.axis_v)};
      boxes[t].extend(flat[t][static_cast<std::size_t>(k)]);
    }
  }
  std::vector<std::size_t> order(cluster.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].min().x() < boxes[b].min().x(); });
  Components components(cluster.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t a = order[i];
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const std::size_t b = order[j];
      if (boxes[b].min().x() > boxes[a].max().x() + settings.touching_m) break;
      if (boxes[b].min().y() > boxes[a].max().y() + settings.touching_m ||
          boxes[a].min().y() > boxes[b].max().y() + settings.touching_m) {
        continue;
      }
      if (components.Find(a) != components.Find(b) && Touch(flat[a], flat[b], settings.touching_m)) {
        components.Join(a, b);
      }
    }
  }
  std::vector<std::vector<TriangleFacts>> regions;
  std::vector<long> region_of(cluster.size(), -1);
  for (std::size_t t = 0; t < cluster.size(); ++t) {
    const std::size_t root = components.Find(t);
    if (region_of[root] < 0) {
      region_of[root] = static_cast<long>(regions.size());
      regions.emplace_back();
    }
    regions[static_cast<std::size_t>(region_of[root])].push_back(cluster[t]);
  }
  return regions;
}

GroundTruthPlane MakeRegion(const std::vector<TriangleFacts>& region, sim::SurfaceClass surface_class) {
  GroundTruthPlane plane;
  plane.surface_class = surface_class;
  plane.label = LabelOf(surface_class);
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const TriangleFacts& triangle : region) {
    normal += triangle.area_m2 * triangle.normal;
    centroid += triangle.area_m2 * triangle.centroid;
    plane.area_m2 += triangle.area_m2;
    plane.triangles.push_back(triangle.index);
  }
  std::sort(plane.triangles.begin(), plane.triangles.end());
  plane.normal = normal.normalized();
  centroid /= plane.area_m2;
  double offset = 0.0;
  for (const TriangleFacts& triangle : region) offset += triangle.area_m2 * plane.normal.dot(triangle.centroid);
  plane.offset_m = offset / plane.area_m2;
  plane.frame = thermal_model::FrameOnPlane(plane.normal, plane.offset_m, centroid);
  return plane;
}

std::vector<GroundTruthPlane> Regions(const sim::TriangleMesh& mesh, const PlaneGroundTruthSettings& settings) {
  std::vector<std::vector<TriangleFacts>> by_class(sim::kSurfaceClassCount);
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const sim::SurfaceClass surface_class = mesh.classes[t];
    if (!settings.include_other_classes && LabelOf(surface_class) == thermal_model::PlaneLabel::kOther) continue;
    const auto& corners = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[corners[0]], b = mesh.vertices[corners[1]], c = mesh.vertices[corners[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    if (cross.norm() <= 1e-12) continue;
    by_class[static_cast<std::size_t>(surface_class)].push_back(
        {t, cross.normalized(), (a + b + c) / 3.0, cross.norm() / 2.0});
  }
  std::vector<GroundTruthPlane> planes;
  for (std::size_t c = 0; c < by_class.size(); ++c) {
    if (by_class[c].empty()) continue;
    for (const auto& cluster : CoplanarClusters(mesh, by_class[c], settings)) {
      for (const auto& region : ConnectedRegions(mesh, cluster, settings)) {
        planes.push_back(MakeRegion(region, static_cast<sim::SurfaceClass>(c)));
      }
    }
  }
  // A stable order for ids: by class, then the region's lowest triangle.
  std::stable_sort(planes.begin(), planes.end(), [](const GroundTruthPlane& a, const GroundTruthPlane& b) {
    return a.surface_class != b.surface_class ? a.surface_class < b.surface_class
                                              : a.triangles.front() < b.triangles.front();
  });
  for (std::size_t i = 0; i < planes.size(); ++i) planes[i].id = static_cast<std::uint32_t>(i);
  return planes;
}

// Samples every region's triangles (one triangle at a time, as SampleSurfaceWithNormals does), with the region each
// sample belongs to.
std::vector<sim::SurfaceSample> SampleRegions(const sim::TriangleMesh& mesh,
                                              const std::vector<GroundTruthPlane>& planes, double spacing_m,
                                              std::vector<std::uint32_t>& region_of_sample) {
  std::vector<sim::SurfaceSample> samples;
  sim::TriangleMesh one;
  one.triangles = {{0, 1, 2}};
  one.classes = {sim::SurfaceClass::kWall};
  for (const GroundTruthPlane& plane : planes) {
    for (const std::uint32_t t : plane.triangles) {
      const auto& corners = mesh.triangles[t];
      one.vertices = {mesh.vertices[corners[0]], mesh.vertices[corners[1]], mesh.vertices[corners[2]]};
      one.classes[0] = mesh.classes[t];
      const auto triangle_samples = sim::SampleSurface(one, spacing_m);
      samples.insert(samples.end(), triangle_samples.begin(), triangle_samples.end());
      region_of_sample.insert(region_of_sample.end(), triangle_samples.size(), plane.id);
    }
  }
  return samples;
}

// Samples no scanner can see whatever points lie near them: those where another surface of the mesh lies on the
// region's plane facing the other way, back to back with it. A box standing on a floor (a mesh file's walls and
// columns are closed boxes) has its bottom face there, buried in the floor, and the floor is buried under it; the
// floor's points around the box's foot come within visible_distance_m of the bottom face's edge, so without this
// the buried face would count as seen.
std::vector<std::uint8_t> BuriedSamples(const sim::TriangleMesh& mesh, const std::vector<GroundTruthPlane>& planes,
                                        const std::vector<sim::SurfaceSample>& samples,
                                        const std::vector<std::uint32_t>& region_of_sample,
                                        const PlaneGroundTruthSettings& settings) {
  const double cos_limit = std::cos(settings.coplanar_angle_deg * M_PI / 180.0);
  // Per region, the back-to-back triangles in its frame.
  std::vector<std::vector<std::array<Eigen::Vector2d, 3>>> facing_back(planes.size());
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& corners = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[corners[0]], b = mesh.vertices[corners[1]], c = mesh.vertices[corners[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    if (cross.norm() <= 1e-12) continue;
    const Eigen::Vector3d normal = cross.normalized();
    for (const GroundTruthPlane& plane : planes) {
      if (normal.dot(plane.normal) > -cos_limit) continue;
      const auto off = [&](const Eigen::Vector3d& x) { return std::abs(plane.normal.dot(x) - plane.offset_m); };
      if (off(a) > settings.coplanar_offset_m || off(b) > settings.coplanar_offset_m ||
          off(c) > settings.coplanar_offset_m) {
        continue;
      }
      const auto flat = thermal_model::ProjectOntoPlane({a, b, c}, plane.frame);
      facing_back[plane.id].push_back({flat[0], flat[1], flat[2]});
    }
  }
  std::vector<std::uint8_t> buried(samples.size(), 0);
  tbb::parallel_for(std::size_t{0}, samples.size(), [&](std::size_t i) {
    const GroundTruthPlane& plane = planes[region_of_sample[i]];
    const auto& triangles = facing_back[plane.id];
    if (triangles.empty()) return;
    const Eigen::Vector2d at = thermal_model::ProjectOntoPlane({samples[i].point}, plane.frame).front();
    for (const auto& triangle : triangles) {
      if (InsideTriangle(at, triangle)) {
        buried[i] = 1;
        return;
      }
    }
  });
  return buried;
}

// A far or grazing surface gets its scan lines farther apart than twice visible_distance_m, so the samples near a
// scan point would have it seen in stripes although the scans saw all of it (a basement ceiling strip 15 m off came
// out 3 m2 short of its 84 m2, the shortfall where the scans were sparsest, and its visible centre 0.3 m off). The
// gaps between seen samples up to `closing_cells` cells of `cell_m` are closed, a morphological closing as the
// outline's hull does, over the region's own samples only: the closing reaches no surface the region lacks.
void CloseGapsBetweenScanLines(const GroundTruthPlane& plane, const std::vector<sim::SurfaceSample>& samples,
                               const std::vector<std::size_t>& members, double cell_m, int closing_cells,
                               std::vector<std::uint8_t>& seen) {
  const int r = closing_cells / 2;
  if (members.empty() || r <= 0 || !(cell_m > 0.0)) return;
  std::vector<Eigen::Vector2d> uv;
  uv.reserve(members.size());
  bool any_seen = false;
  for (const std::size_t i : members) {
    const Eigen::Vector3d relative = samples[i].point - plane.frame.origin;
    uv.emplace_back(relative.dot(plane.frame.axis_u), relative.dot(plane.frame.axis_v));
    any_seen = any_seen || seen[i] != 0;
  }
  if (!any_seen) return;
  Eigen::Vector2d low = uv.front(), high = uv.front();
  for (const Eigen::Vector2d& p : uv) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const double width_cells = std::floor((high.x() - low.x()) / cell_m) + 1 + 2 * r;
  const double height_cells = std::floor((high.y() - low.y()) / cell_m) + 1 + 2 * r;
  if (width_cells * height_cells > 2e8) return;  // a region of 180 km2 at 3 cm: not a building's
  const int width = static_cast<int>(width_cells), height = static_cast<int>(height_cells);
  const auto cell_of = [&](const Eigen::Vector2d& p) {
    const int i = static_cast<int>(std::floor((p.x() - low.x()) / cell_m)) + r;
    const int j = static_cast<int>(std::floor((p.y() - low.y()) / cell_m)) + r;
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
  };
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (seen[members[k]]) cells[cell_of(uv[k])] = 1;
  }
  // A square filter of half-width r, rows then columns; outside the raster counts as empty, which only the margin
  // of r cells, holding no sample, feels.
  const auto filter = [&](bool dilate) {
    std::vector<std::uint8_t> out(cells.size());
    for (int pass = 0; pass < 2; ++pass) {
      const int lines = pass == 0 ? height : width, length = pass == 0 ? width : height;
      for (int line = 0; line < lines; ++line) {
        for (int at = 0; at < length; ++at) {
          std::uint8_t value = dilate ? 0 : 1;
          for (int d = -r; d <= r; ++d) {
            const int k = at + d;
            const std::uint8_t cell = k < 0 || k >= length
                                          ? 0
                                          : cells[pass == 0 ? static_cast<std::size_t>(line) * width + k
                                                            : static_cast<std::size_t>(k) * width + line];
            value = dilate ? std::max(value, cell) : std::min(value, cell);
          }
          out[pass == 0 ? static_cast<std::size_t>(line) * width + at : static_cast<std::size_t>(at) * width + line] =
              value;
        }
      }
      std::swap(cells, out);
    }
  };
  filter(/*dilate=*/true);
  filter(/*dilate=*/false);
  // Only inside the closed cells (all four neighbours closed too): a cell on the seen part's edge holds samples up to
  // a cell beyond the last seen one, which would move every edge out.
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::size_t c = cell_of(uv[k]);
    const std::size_t row = static_cast<std::size_t>(width);
    if (cells[c] && cells[c - 1] && cells[c + 1] && cells[c - row] && cells[c + row]) seen[members[k]] = 1;
  }
}

using Segment2 = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

// The region's own edges in its frame: the triangle edges no other triangle of the region shares.
std::vector<Segment2> RegionBoundary(const sim::TriangleMesh& mesh, const GroundTruthPlane& plane) {
  using Key = std::array<long long, 6>;
  const auto quantised = [](const Eigen::Vector3d& x) {
    return std::array<long long, 3>{std::llround(x.x() * 1e6), std::llround(x.y() * 1e6), std::llround(x.z() * 1e6)};
  };
  std::map<Key, std::pair<int, Segment2>> edges;
  for (const std::uint32_t t : plane.triangles) {
    const auto& corners = mesh.triangles[t];
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = mesh.vertices[corners[k]];
      const Eigen::Vector3d& b = mesh.vertices[corners[(k + 1) % 3]];
      auto qa = quantised(a), qb = quantised(b);
      if (qb < qa) std::swap(qa, qb);
      const Key key{qa[0], qa[1], qa[2], qb[0], qb[1], qb[2]};
      auto& entry = edges[key];
      ++entry.first;
      const auto flat = thermal_model::ProjectOntoPlane({a, b}, plane.frame);
      entry.second = {flat[0], flat[1]};
    }
  }
  std::vector<Segment2> boundary;
  for (const auto& [key, entry] : edges) {
    if (entry.first == 1) boundary.push_back(entry.second);
  }
  return boundary;
}

// The outline runs through the outermost visible samples, up to a sample spacing inside the region's real edges;
// vertexes that close to an edge move onto it (onto the corner where two edges meet), so the boundary error measures
// the map, not the sampling. Shadow boundaries, where the scans stopped seeing the region, stay as sampled.
void SnapToRegionEdges(std::vector<thermal_model::Polygon2>& outline, const std::vector<Segment2>& boundary,
                       double reach_m) {
  const auto snap = [&](Eigen::Vector2d& vertex) {
    struct Near {
      double distance;
      Eigen::Vector2d foot, direction;
    };
    std::vector<Near> near;
    for (const auto& [a, b] : boundary) {
      const Eigen::Vector2d ab = b - a;
      const double length2 = ab.squaredNorm();
      if (length2 <= 0.0) continue;
      const Eigen::Vector2d foot = a + std::clamp((vertex - a).dot(ab) / length2, 0.0, 1.0) * ab;
      const double distance = (vertex - foot).norm();
      if (distance <= reach_m) near.push_back({distance, foot, ab / std::sqrt(length2)});
    }
    if (near.empty()) return;
    std::sort(near.begin(), near.end(), [](const Near& x, const Near& y) { return x.distance < y.distance; });
    Eigen::Vector2d snapped = near.front().foot;
    for (std::size_t k = 1; k < near.size(); ++k) {
      const Eigen::Vector2d& d1 = near.front().direction;
      const Eigen::Vector2d& d2 = near[k].direction;
      const double cross = d1.x() * d2.y() - d1.y() * d2.x();
      if (std::abs(cross) < 0.1) continue;  // parallel edges: no corner between them
      // The corner where the two edges' lines meet.
      const Eigen::Vector2d offset = near[k].foot - near.front().foot;
      const double along = (offset.x() * d2.y() - offset.y() * d2.x()) / cross;
      const Eigen::Vector2d corner = near.front().foot + along * d1;
      if ((corner - vertex).norm() <= 2.0 * reach_m) snapped = corner;
      break;
    }
    vertex = snapped;
  };
  for (auto& polygon : outline) {
    for (auto& vertex : polygon.outline) snap(vertex);
    for (auto& hole : polygon.holes) {
      for (auto& vertex : hole) snap(vertex);
    }
  }
}

// The visible samples' area, area centroid and outline.
void SummariseVisible(const sim::TriangleMesh& mesh, GroundTruthPlane& plane,
                      const PlaneGroundTruthSettings& settings) {
  plane.visible_area_m2 = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < plane.visible_samples.size(); ++i) {
    plane.visible_area_m2 += plane.visible_sample_area_m2[i];
    moment += plane.visible_sample_area_m2[i] * plane.visible_samples[i];
  }
  if (plane.visible_area_m2 <= 0.0) return;
  plane.visible_centroid = moment / plane.visible_area_m2;
  // Cells of the sample spacing; gaps of up to closing_gap_m between samples close.
  const thermal_model::ConcaveHullSettings hull{.cell_m = settings.sample_spacing_m,
                                                .closing_gap_m = settings.closing_gap_m,
                                                .min_area_m2 = settings.outline_min_area_m2};
  plane.visible_outline =
      thermal_model::ConcaveHull(thermal_model::ProjectOntoPlane(plane.visible_samples, plane.frame), hull);
  SnapToRegionEdges(plane.visible_outline, RegionBoundary(mesh, plane), 1.5 * settings.sample_spacing_m);
}

std::vector<GroundTruthPlane> WithVisibleSamples(const sim::TriangleMesh& mesh,
                                                 const std::vector<Eigen::Vector3d>* scan_points_world,
                                                 const PlaneGroundTruthSettings& settings) {
  std::vector<GroundTruthPlane> planes = Regions(mesh, settings);
  std::vector<std::uint32_t> region_of_sample;
  const auto samples = SampleRegions(mesh, planes, settings.sample_spacing_m, region_of_sample);
  std::vector<std::uint8_t> visible = scan_points_world == nullptr
                                          ? std::vector<std::uint8_t>(samples.size(), 1)
                                          : CoveredSamples(samples, *scan_points_world, settings.visible_distance_m);
  const std::vector<std::uint8_t> buried = BuriedSamples(mesh, planes, samples, region_of_sample, settings);
  if (scan_points_world != nullptr) {
    for (std::size_t i = 0; i < samples.size(); ++i) visible[i] = visible[i] && !buried[i];
    std::vector<std::vector<std::size_t>> members(planes.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!buried[i]) members[region_of_sample[i]].push_back(i);
    }
    // Cells of half the sample spacing, so a cell holding a seen sample takes in at most 1.5 cm more of the edge.
    const double cell_m = settings.sample_spacing_m / 2.0;
    const int closing_cells = static_cast<int>(std::floor(settings.closing_gap_m / cell_m + 1e-9));
    tbb::parallel_for(std::size_t{0}, planes.size(), [&](std::size_t p) {
      CloseGapsBetweenScanLines(planes[p], samples, members[p], cell_m, closing_cells, visible);
    });
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!visible[i] || buried[i]) continue;
    GroundTruthPlane& plane = planes[region_of_sample[i]];
    plane.visible_samples.push_back(samples[i].point);
    plane.visible_sample_area_m2.push_back(samples[i].area_m2);
  }
  for (GroundTruthPlane& plane : planes) SummariseVisible(mesh, plane, settings);
  return planes;
}

}  // namespace

std::vector<GroundTruthPlane> PlaneRegions(const sim::TriangleMesh& mesh, const PlaneGroundTruthSettings& settings) {
  return WithVisibleSamples(mesh, nullptr, settings);
}

std::vector<GroundTruthPlane> GroundTruthPlanes(const sim::TriangleMesh& mesh,
                                                const std::vector<Eigen::Vector3d>& scan_points_world,
                                                const PlaneGroundTruthSettings& settings) {
  return WithVisibleSamples(mesh, &scan_points_world, settings);
}

}  // namespace vantage::eval
