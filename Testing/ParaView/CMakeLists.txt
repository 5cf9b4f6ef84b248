# The plugin in ParaView's clients: pvpython (client + built-in server) and
# pvbatch on a sphere; the XML and its generated help; pvbatch under MPI on a
# split surface; pvbatch rendering under Xvfb; the paraview GUI under Xvfb.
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
add_test(NAME paraview.pvpython.Defaults
  COMMAND "${SURFACEGEODESICS_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginDefaults.py")
set_tests_properties(paraview.pvpython.SpherePath paraview.pvbatch.SpherePath
                     paraview.pvpython.Defaults PROPERTIES
  LABELS paraview
  TIMEOUT 120
  ENVIRONMENT "${_env}")

# The XML against the filter and the generated help pages (XML_DOCUMENTATION).
add_test(NAME paraview.help.Documentation
  COMMAND "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginDocumentation.py"
          "${CMAKE_SOURCE_DIR}/Plugin/SurfaceGeodesicPath.xml"
          "${CMAKE_BINARY_DIR}/Plugin/paraview_help")
set_tests_properties(paraview.help.Documentation PROPERTIES
  LABELS paraview
  TIMEOUT 60
  ENVIRONMENT "${_env}")

# The tests below need tools a build machine may lack (mpiexec, xvfb-run):
# run-if-found.sh, run-xvfb.sh and run-gui-test.sh exit 77 when one is
# missing, and ctest reports the test as skipped instead of failed.
# Tools/setup-debian.sh installs them, so on CI they run.
set(_run_if_found "${CMAKE_CURRENT_SOURCE_DIR}/run-if-found.sh")
set(_mesh "${SURFACEGEODESICS_DATA_DIR}/terrain.vtp")
set(_output "${SURFACEGEODESICS_TEST_OUTPUT_DIR}/paraview")
file(MAKE_DIRECTORY "${_output}")

# pvbatch under MPI on 2 ranks, the surface split by D3: the same path as
# serial. mpiexec from find_package(MPI) (ParaView's config runs it), else
# from PATH; Open MPI needs --allow-run-as-root (CI containers run as root)
# and --oversubscribe (2 ranks on a machine with fewer free slots).
if (NOT MPIEXEC_EXECUTABLE)
  find_package(MPI QUIET COMPONENTS C)
endif ()
if (MPIEXEC_EXECUTABLE)
  set(_mpiexec "${MPIEXEC_EXECUTABLE}")
else ()
  find_program(SURFACEGEODESICS_MPIEXEC NAMES mpiexec mpirun)
  set(_mpiexec "${SURFACEGEODESICS_MPIEXEC}")
endif ()
if (NOT _mpiexec)
  set(_mpiexec mpiexec) # not found now: run-if-found.sh skips the test
endif ()
set(_mpiexec_flags)
set(_numproc_flag "${MPIEXEC_NUMPROC_FLAG}")
if (NOT _numproc_flag)
  set(_numproc_flag -n)
endif ()
execute_process(COMMAND "${_mpiexec}" --version
  OUTPUT_VARIABLE _mpiexec_version ERROR_QUIET RESULT_VARIABLE _mpiexec_result)
if (_mpiexec_result EQUAL 0 AND _mpiexec_version MATCHES "Open MPI|OpenRTE")
  set(_mpiexec_flags --allow-run-as-root --oversubscribe)
endif ()
add_test(NAME paraview.mpi.SplitSurface
  COMMAND sh "${_run_if_found}" "${_mpiexec}" --
          "${_mpiexec}" ${_mpiexec_flags} ${_numproc_flag} 2
          "${SURFACEGEODESICS_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginParallel.py" "${_mesh}")

# pvbatch under Xvfb: the surface and its path rendered to a PNG, checked.
add_test(NAME paraview.xvfb.RenderPath
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run-xvfb.sh"
          "${SURFACEGEODESICS_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRender.py"
          "${_mesh}" "${_output}")

# The paraview GUI under Xvfb: plugin loaded by name, the filter applied from
# Python and from the Filters menu, its saved output checked.
find_program(SURFACEGEODESICS_PARAVIEW paraview)
get_filename_component(_plugin_dir "${SURFACEGEODESICS_PLUGIN_FILE}" DIRECTORY)
set(_paraview "${SURFACEGEODESICS_PARAVIEW}")
if (NOT _paraview)
  set(_paraview paraview) # not found now: run-gui-test.sh skips the test
endif ()
add_test(NAME paraview.gui.FiltersMenu
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run-gui-test.sh" "${_paraview}"
          "${_plugin_dir}"
          "${_mesh}" "${_output}" "${SURFACEGEODESICS_PYTHON_EXECUTABLE}")

# The paraview GUI as a user drives it (xdotool, ImageMagick's import): open
# spot.obj, Apply the filter, point at the surface and press P, Apply; the
# screenshots and the saved path are checked against geodesic-path.
add_test(NAME paraview.gui.ApplyAndPick
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run-gui-apply-test.sh" "${_paraview}"
          "${_plugin_dir}" "${SURFACEGEODESICS_SHARED_DATA_DIR}/meshes/spot.obj"
          "${_output}/gui-apply" "${SURFACEGEODESICS_PYTHON_EXECUTABLE}"
          "$<TARGET_FILE:geodesic-path>")
# RUN_SERIAL: its events wait fixed times for the driver, and its software
# rendering would slow the timed core tests running beside it.
set_tests_properties(paraview.gui.ApplyAndPick PROPERTIES
  LABELS paraview
  TIMEOUT 200
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE
  ENVIRONMENT "${_env}")

set_tests_properties(paraview.mpi.SplitSurface paraview.xvfb.RenderPath paraview.gui.FiltersMenu
  PROPERTIES
    LABELS paraview
    TIMEOUT 120
    SKIP_RETURN_CODE 77
    ENVIRONMENT "${_env}")
# Two `xvfb-run -a` starting at once can pick the same display number
# (run-xvfb.sh also retries when that happens).
set_tests_properties(paraview.xvfb.RenderPath paraview.gui.FiltersMenu PROPERTIES
  RESOURCE_LOCK xvfb)
