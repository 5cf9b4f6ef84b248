# The plugin in ParaView's Python clients: pvpython (client + built-in
# server) and pvbatch (batch, no rendering needed here).
find_program(SURFACEGEODESICS_PVPYTHON pvpython)
find_program(SURFACEGEODESICS_PVBATCH pvbatch)
if (NOT SURFACEGEODESICS_PVPYTHON OR NOT SURFACEGEODESICS_PVBATCH)
  message(FATAL_ERROR "pvpython and pvbatch are needed for the ParaView tests "
    "(Debian: apt-get install paraview python3-paraview).")
endif ()

set(_env
  "PYTHONPATH=${SURFACEGEODESICS_PYTHONPATH}"
  "SURFACEGEODESICS_PLUGIN=${SURFACEGEODESICS_PLUGIN_FILE}")

add_test(NAME paraview.pvpython.SpherePath
  COMMAND "${SURFACEGEODESICS_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSphere.py")
add_test(NAME paraview.pvbatch.SpherePath
  COMMAND "${SURFACEGEODESICS_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSphere.py")
set_tests_properties(paraview.pvpython.SpherePath paraview.pvbatch.SpherePath PROPERTIES
  LABELS paraview
  TIMEOUT 120
  ENVIRONMENT "${_env}")
