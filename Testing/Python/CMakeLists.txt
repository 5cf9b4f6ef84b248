# VTK pipeline tests of the Python wrapping, run by the system Python that
# Debian's VTK modules are built for (not the `python3` first on PATH).
set(surfacegeodesics_python_tests
  TestFilterPipeline
  TestFilterErrors
  TestConsistency
  TestCopiedPoles)
# The README's Python example (written with the README).
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/TestReadmeExample.py")
  list(APPEND surfacegeodesics_python_tests TestReadmeExample)
endif ()
foreach (test IN LISTS surfacegeodesics_python_tests)
  add_test(NAME python.${test}
    COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties(python.${test} PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${SURFACEGEODESICS_PYTHONPATH};SURFACEGEODESICS_TEST_OUTPUT_DIR=${SURFACEGEODESICS_TEST_OUTPUT_DIR};SURFACEGEODESICS_DATA_DIR=${SURFACEGEODESICS_DATA_DIR}")
endforeach ()
# Recomputes the path the C++ test wrote and compares them.
set_tests_properties(python.TestConsistency PROPERTIES
  FIXTURES_REQUIRED surfacegeodesics_cxx_reference)
