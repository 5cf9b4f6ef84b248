# geodesic-compare: command-line regression check of a path polyline against
# a baseline (vtkGeodesicPathComparison). Built inside the top-level project,
# which has found VTK or ParaView and built SurfaceGeodesics::FiltersGeodesic.
add_executable(geodesic-compare
  geodesic-compare.cxx)
target_link_libraries(geodesic-compare
  PRIVATE
    SurfaceGeodesics::FiltersGeodesic
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOLegacy
    VTK::IOXML)
vtk_module_autoinit(
  TARGETS geodesic-compare
  MODULES SurfaceGeodesics::FiltersGeodesic VTK::IOLegacy VTK::IOXML)
install(TARGETS geodesic-compare RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# Exit codes and report text on committed baselines and perturbed copies.
if (BUILD_TESTING)
  add_test(NAME cli.geodesic-compare
    COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/test_geodesic_compare.py"
            "$<TARGET_FILE:geodesic-compare>")
  set_tests_properties(cli.geodesic-compare PROPERTIES
    LABELS "cli;baselines"
    ENVIRONMENT "PYTHONPATH=${SURFACEGEODESICS_PYTHONPATH};SURFACEGEODESICS_DATA_DIR=${CMAKE_SOURCE_DIR}/Data;SURFACEGEODESICS_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/test-output")
endif ()
