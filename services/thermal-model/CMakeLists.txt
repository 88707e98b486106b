# The building model (thermal-model service): lib/ holds the parametric expression map (wall-climbing paper III.B,
# one file per step) and, later, the thermal model; server/ the gRPC binding.
add_library(vantage_thermal_model STATIC lib/src/plane.cpp)
target_include_directories(vantage_thermal_model PUBLIC lib/include PRIVATE lib/src)
target_link_libraries(vantage_thermal_model PUBLIC vantage_geometry Eigen3::Eigen TBB::tbb)
vantage_warnings(vantage_thermal_model)

# --- segmentation and the incremental map: voxel filter, outlier removal, normals, region growing, RANSAC,
# --- projection, merging, labels, PlaneMap
target_sources(vantage_thermal_model PRIVATE)

# --- polygons: concave hull, Douglas–Peucker, area, containment, triangulation
target_sources(vantage_thermal_model PRIVATE lib/src/plane_projection.cpp lib/src/concave_hull.cpp
  lib/src/douglas_peucker.cpp lib/src/polygon_measures.cpp lib/src/polygon_triangulation.cpp)

# --- unit tests of the segmentation and the map


# --- unit tests of the polygons
foreach(step projection measures triangulation hull simplify random)
  vantage_unit_test(thermal_polygon_${step}_test vantage_thermal_model)
endforeach()


# --- the gRPC server (vantage-thermal-model) and its tests

