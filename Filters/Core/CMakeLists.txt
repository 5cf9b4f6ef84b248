# The VTK-free geodesic core: C++17, no dependency but the standard library.
add_library(geodesic_core STATIC
  src/batch_paths.cpp
  src/closest_point.cpp
  src/default_endpoints.cpp
  src/edge_path.cpp
  src/landmark_bounds.cpp
  src/lost_surface.cpp
  src/exact_geodesic.cpp
  src/exact_geodesic_mesh.cpp
  src/exact_geodesic_trace.cpp
  src/window_overlap.cpp
  src/fan_minimizer.cpp
  src/fan_search.cpp
  src/flat_triangles.cpp
  src/flip_out.cpp
  src/front_end.cpp
  src/geodesic_solver.cpp
  src/intrinsic_triangulation.cpp
  src/intrinsic_triangulation_trace.cpp
  src/parallel_starts.cpp
  src/path_relaxer.cpp
  src/point_welding.cpp
  src/polygon_triangulation.cpp
  src/search_graph.cpp
  src/sleeve_straightener.cpp
  src/spatial_order.cpp
  src/surface_point.cpp
  src/triangle_mesh.cpp
)
add_library(SurfaceGeodesics::Core ALIAS geodesic_core)
target_include_directories(geodesic_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(geodesic_core PUBLIC cxx_std_17)
# computePaths (batch_paths.h) runs on std::thread.
find_package(Threads REQUIRED)
target_link_libraries(geodesic_core PUBLIC Threads::Threads)
# Linked into the shared VTK module library.
set_target_properties(geodesic_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(geodesic_core PRIVATE -Wall -Wextra -Wpedantic)
endif ()
