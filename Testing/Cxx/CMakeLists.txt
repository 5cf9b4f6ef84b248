# GoogleTest suite of the VTK filter, driven through real VTK pipelines.
add_executable(geodesic_filter_tests
  TestSurfaceGeodesicInputs.cxx
  TestSurfaceGeodesicPath.cxx
  TestSurfaceGeodesicPathErrors.cxx
  TestSurfaceGeodesicPathGlobal.cxx
  TestSurfaceGeodesicPathThreads.cxx
  TestSurfaceGeodesicPathUpdates.cxx
  FilterTestUtilities.cxx
  FilterTestUtilities.h)
target_link_libraries(geodesic_filter_tests PRIVATE
  SurfaceGeodesics::FiltersGeodesic
  SurfaceGeodesics::Core
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersSources
  VTK::ImagingCore
  VTK::IOGeometry
  VTK::IOXML
  GTest::gtest
  GTest::gtest_main)
target_compile_definitions(geodesic_filter_tests PRIVATE
  SURFACEGEODESICS_DATA_DIR="${SURFACEGEODESICS_DATA_DIR}"
  SURFACEGEODESICS_TEST_OUTPUT_DIR="${SURFACEGEODESICS_TEST_OUTPUT_DIR}"
  SURFACEGEODESICS_SHARED_DATA_DIR="${SURFACEGEODESICS_SHARED_DATA_DIR}")
# Reference.* writes the path the Python tests compare against; it runs as
# its own fixture so the Python consistency test can require it.
gtest_discover_tests(geodesic_filter_tests
  TEST_PREFIX "filter."
  DISCOVERY_TIMEOUT 60)
add_test(NAME filter.write_reference
  COMMAND geodesic_filter_tests --gtest_filter=Reference.*)
set_tests_properties(filter.write_reference PROPERTIES
  FIXTURES_SETUP surfacegeodesics_cxx_reference)
