# Tests: GoogleTest for the core (Core) and the VTK filter (Cxx),
# /usr/bin/python3 VTK pipeline tests (Python), pvpython/pvbatch plugin tests
# (ParaView, only with the plugin).
set(SURFACEGEODESICS_DATA_DIR "${CMAKE_SOURCE_DIR}/Data")
# Scratch space for files written by tests.
set(SURFACEGEODESICS_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${SURFACEGEODESICS_TEST_OUTPUT_DIR}")

add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Baselines)
if (SURFACEGEODESICS_BUILD_PLUGIN)
  add_subdirectory(ParaView)
endif ()
