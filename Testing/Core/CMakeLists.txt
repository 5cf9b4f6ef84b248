# GoogleTest suite of the VTK-free core.
add_executable(geodesic_core_tests
  test_bad_input.cpp
  test_batch.cpp
  test_both_starts_at_once.cpp
  test_bad_meshes.cpp
  test_closest_point.cpp
  test_degenerate_surfaces.cpp
  degenerate_meshes.cpp
  test_developable.cpp
  test_fan_minimizer.cpp
  test_flip_out.cpp
  test_fuzz.cpp
  test_hard_meshes.cpp
  test_initial_path.cpp
  test_real_meshes.cpp
  test_global.cpp
  test_global_rounding.cpp
  test_seed_examples.cpp
  test_sleeve_straightener.cpp
  test_solver.cpp
  test_triangle_mesh.cpp
  test_vertex_order.cpp
  test_mesh_generators.cpp
  test_meshes.cpp
  test_point_welding.cpp
  test_polygon_triangulation.cpp
  test_radix_heap.cpp
)
target_link_libraries(geodesic_core_tests PRIVATE SurfaceGeodesics::Core GTest::gtest GTest::gtest_main)
# test_sleeve_straightener.cpp, test_radix_heap.cpp, test_flip_out.cpp and test_global_rounding.cpp
# test internal classes of the core.
target_include_directories(geodesic_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core/src)
target_compile_definitions(geodesic_core_tests PRIVATE
  GEODESIC_SHARED_DATA_DIR="${SURFACEGEODESICS_SHARED_DATA_DIR}")
gtest_discover_tests(geodesic_core_tests DISCOVERY_TIMEOUT 60)
