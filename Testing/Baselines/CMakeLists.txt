# Baseline regression tests: every case of cases.json through the VTK filter
# compared with its committed <case>.vtp (one ctest per case), a few cases
# through the ParaView plugin in pvpython, the comparison's own tests (C++
# and a deliberately perturbed result) and the README's example. No test
# writes a baseline: Tools/regenerate-baselines.sh does, on purpose only.
set(_cases_file "${CMAKE_CURRENT_SOURCE_DIR}/cases.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_cases_file}")
file(READ "${_cases_file}" _cases_json)
string(JSON _count LENGTH "${_cases_json}" cases)
set(surfacegeodesics_baseline_cases)
math(EXPR _last "${_count} - 1")
foreach (_i RANGE ${_last})
  string(JSON _name GET "${_cases_json}" cases ${_i} name)
  list(APPEND surfacegeodesics_baseline_cases "${_name}")
endforeach ()

set(_output_dir "${SURFACEGEODESICS_TEST_OUTPUT_DIR}/baselines")
file(MAKE_DIRECTORY "${_output_dir}")
set(_env
  "PYTHONPATH=${SURFACEGEODESICS_PYTHONPATH}"
  "SURFACEGEODESICS_DATA_DIR=${SURFACEGEODESICS_DATA_DIR}"
  "SURFACEGEODESICS_TEST_OUTPUT_DIR=${_output_dir}")

foreach (_name IN LISTS surfacegeodesics_baseline_cases)
  add_test(NAME baselines.case.${_name}
    COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestBaselines.py" "${_name}")
endforeach ()
add_test(NAME baselines.table
  COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBaselineTable.py")
add_test(NAME baselines.comparison_failure
  COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestComparisonFailure.py")
# The README's example of a user's own baseline test, as written.
add_test(NAME baselines.readme_example
  COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
          "${CMAKE_SOURCE_DIR}/Testing/Python/TestBaselineExample.py")
set(_python_tests baselines.table baselines.comparison_failure baselines.readme_example)
foreach (_name IN LISTS surfacegeodesics_baseline_cases)
  list(APPEND _python_tests baselines.case.${_name})
endforeach ()
set_tests_properties(${_python_tests} PROPERTIES
  LABELS "python;baselines"
  ENVIRONMENT "${_env}")

# vtkGeodesicPathComparison from C++: a pipeline against a written baseline,
# a perturbed point, hand-made polylines with known distances.
add_executable(geodesic_comparison_tests TestGeodesicPathComparison.cxx)
target_link_libraries(geodesic_comparison_tests PRIVATE
  SurfaceGeodesics::FiltersGeodesic
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  GTest::gtest
  GTest::gtest_main)
target_compile_definitions(geodesic_comparison_tests PRIVATE
  SURFACEGEODESICS_DATA_DIR="${SURFACEGEODESICS_DATA_DIR}"
  SURFACEGEODESICS_TEST_OUTPUT_DIR="${_output_dir}")
gtest_discover_tests(geodesic_comparison_tests
  TEST_PREFIX "baselines.cxx."
  PROPERTIES LABELS "baselines"
  DISCOVERY_TIMEOUT 60)

# The plugin in pvpython on some of the cases (vertex ids, picked
# coordinates in both modes, a closed loop of waypoint ids, the saddle vertex).
if (SURFACEGEODESICS_BUILD_PLUGIN)
  find_program(SURFACEGEODESICS_PVPYTHON pvpython)
  if (NOT SURFACEGEODESICS_PVPYTHON)
    message(FATAL_ERROR "pvpython is needed for the ParaView baseline tests.")
  endif ()
  foreach (_name IN ITEMS sphere_vertices terrain_picked terrain_picked_local torus_closed_loop
                         saddle_through_vertex)
    if (NOT _name IN_LIST surfacegeodesics_baseline_cases)
      message(FATAL_ERROR "Testing/Baselines: no case ${_name} in cases.json for pvpython")
    endif ()
    add_test(NAME baselines.pvpython.${_name}
      COMMAND "${SURFACEGEODESICS_PVPYTHON}" --force-offscreen-rendering
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginBaselines.py" "${_name}")
    set_tests_properties(baselines.pvpython.${_name} PROPERTIES
      LABELS "paraview;baselines"
      TIMEOUT 120
      ENVIRONMENT "${_env};SURFACEGEODESICS_PLUGIN=${SURFACEGEODESICS_PLUGIN_FILE}")
  endforeach ()
endif ()
