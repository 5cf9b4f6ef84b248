# geodesic-path: command-line tool, mesh file -> vtkSurfaceGeodesicPath ->
# polyline file. Built inside the top-level project (which has found VTK or
# ParaView and built the module SurfaceGeodesics::FiltersGeodesic).
add_executable(geodesic-path
  exit_codes.h
  geodesic-path.cxx
  mesh_io.cxx
  mesh_io.h
  mesh_parser_support.cxx
  mesh_parser_support.h
  mesh_parsers.h
  obj_parser.cxx
  ply_parser.cxx
  pairs_csv.cxx
  pairs_csv.h
  pairs_mode.cxx
  pairs_mode.h
  stl_parser.cxx)
# --pairs (pairs_mode.cxx) uses the module's topology and endpoint checks
# (its internal headers, exported by the library) and the core's batch.
target_include_directories(geodesic-path PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Geodesic")
target_link_libraries(geodesic-path
  PRIVATE
    SurfaceGeodesics::FiltersGeodesic
    SurfaceGeodesics::Core
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::IOLegacy
    VTK::IOXML)
vtk_module_autoinit(
  TARGETS geodesic-path
  MODULES SurfaceGeodesics::FiltersGeodesic VTK::FiltersCore VTK::IOLegacy VTK::IOXML)
install(TARGETS geodesic-path RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The tool's tests: exit codes, messages, and the same path as the filter
# (run by the Python that has VTK, which also drives the filter directly).
if (BUILD_TESTING)
  add_test(NAME cli.geodesic-path
    COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/test_geodesic_path.py"
            "$<TARGET_FILE:geodesic-path>")
  set_tests_properties(cli.geodesic-path PROPERTIES
    LABELS "cli"
    ENVIRONMENT "PYTHONPATH=${SURFACEGEODESICS_PYTHONPATH};SURFACEGEODESICS_DATA_DIR=${CMAKE_SOURCE_DIR}/Data;SURFACEGEODESICS_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/test-output;SURFACEGEODESICS_SHARED_DATA_DIR=${SURFACEGEODESICS_SHARED_DATA_DIR}")
endif ()

# --pairs: the batch against the filter on each pair, threads, bad pairs and
# malformed pairs files.
if (BUILD_TESTING)
  add_test(NAME cli.geodesic-path-pairs
    COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/test_pairs.py"
            "$<TARGET_FILE:geodesic-path>")
  set_tests_properties(cli.geodesic-path-pairs PROPERTIES
    LABELS "cli"
    ENVIRONMENT "PYTHONPATH=${SURFACEGEODESICS_PYTHONPATH};SURFACEGEODESICS_DATA_DIR=${CMAKE_SOURCE_DIR}/Data;SURFACEGEODESICS_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/test-output")
endif ()

# Malformed and fuzzed OBJ/PLY/STL files: exit 3 with the line or byte,
# never a crash.
if (BUILD_TESTING)
  add_test(NAME cli.malformed-files
    COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/test_malformed_files.py"
            "$<TARGET_FILE:geodesic-path>")
  set_tests_properties(cli.malformed-files PROPERTIES
    LABELS "cli"
    TIMEOUT 300
    ENVIRONMENT "SURFACEGEODESICS_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/test-output")
endif ()
