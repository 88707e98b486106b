#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/mesh.hpp"
#include "vantage/thermal_model/plane.hpp"

namespace vantage::eval {

struct PlaneGroundTruthSettings {
  // Triangles are coplanar when their normals are within this angle (same facing side) and their vertexes within
  // this distance of the region's plane.
  double coplanar_angle_deg = 0.5;
  double coplanar_offset_m = 0.01;
  // Coplanar triangles closer than this to each other (in the plane) are one region, so a T-junction joins them.
  double touching_m = 0.01;
  // The region's surface is sampled this densely; a sample is visible when a scan point lies within visible_distance_m.
  double sample_spacing_m = 0.03;
  double visible_distance_m = 0.02;
  // Gaps between visible samples up to this wide close (into the visible area and the outline): scan lines on a far
  // or grazing surface lie farther apart than 2 · visible_distance_m, yet the scans saw the surface between them.
  // Like the plane map's closing_gap_m (0.15 m, closing up to 0.10 m on its 5 cm cells).
  double closing_gap_m = 0.12;
  // Visible patches smaller than this are left out of the visible outline (not out of the visible area): the plane
  // map drops planes below its min_plane_area_m2, so specks seen through gaps would only inflate the boundary error.
  double outline_min_area_m2 = 0.25;
  // Regions of the other classes (columns, beams, doors, windows, ducts, pipes, furniture) are kept too, labelled
  // kOther, so the score can tell a wall found on a column's face from one found on nothing.
  bool include_other_classes = true;
};

// One planar region of a world's mesh: coplanar, connected triangles of one surface class (wall, floor and ceiling
// give the structural labels, every other class kOther), and the part of it a mission's scans saw. World frame.
struct GroundTruthPlane {
  std::uint32_t id = 0;  // index in the list GroundTruthPlanes returns
  thermal_model::PlaneLabel label = thermal_model::PlaneLabel::kOther;
  sim::SurfaceClass surface_class = sim::SurfaceClass::kWall;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the exposed side's, unit
  double offset_m = 0.0;                              // normal · x = offset_m on the plane
  thermal_model::PlaneFrame frame;                    // FrameOnPlane(normal, offset_m, the region's centroid)
  std::vector<std::uint32_t> triangles;               // the mesh's triangles of the region
  double area_m2 = 0.0;                               // the whole region's

  // The visible part: the samples of the region with a scan point within visible_distance_m, and those in gaps
  // between them up to closing_gap_m wide, none buried (back to back with another surface), each standing for
  // its area; their total, their area centroid, and their outline (ConcaveHull of the samples in `frame`, one
  // polygon per visible patch, largest first).
  std::vector<Eigen::Vector3d> visible_samples;
  std::vector<double> visible_sample_area_m2;
  double visible_area_m2 = 0.0;
  Eigen::Vector3d visible_centroid = Eigen::Vector3d::Zero();
  std::vector<thermal_model::Polygon2> visible_outline;

  bool structural() const { return label != thermal_model::PlaneLabel::kOther; }
};

// The mesh's planar regions, each with every sample visible (as if the scans saw all of it) except where another
// surface lies back to back with it (a box's face on the floor): the ground truth before visibility, for tests and
// for counting regions.
std::vector<GroundTruthPlane> PlaneRegions(const sim::TriangleMesh& mesh,
                                           const PlaneGroundTruthSettings& settings = {});

// The mesh's planar regions restricted to what registered scan points (world frame) saw, never where another surface
// lies back to back with them. Regions the scans did not
// see at all are kept with a visible area of 0, so ids are those of PlaneRegions.
std::vector<GroundTruthPlane> GroundTruthPlanes(const sim::TriangleMesh& mesh,
                                                const std::vector<Eigen::Vector3d>& scan_points_world,
                                                const PlaneGroundTruthSettings& settings = {});

}  // namespace vantage::eval
