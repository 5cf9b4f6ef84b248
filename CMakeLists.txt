# SurfaceGeodesics: exact shortest geodesic paths on triangle meshes, certified.
#
# One configure builds the VTK-free core (Filters/Core), the VTK module
# SurfaceGeodesics::FiltersGeodesic (Filters/Geodesic) with its Python wrapping
# (package `surfacegeodesics`), the ParaView plugin (Plugin/) and the tests.
#
#   SURFACEGEODESICS_BUILD_PLUGIN=ON  (default): find_package(ParaView).
#   SURFACEGEODESICS_BUILD_PLUGIN=OFF: find_package(VTK) only, e.g. against
#     -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk; builds the
#     module and its Python wrapping, so that CI proves the module does not
#     depend on ParaView.
#   SURFACEGEODESICS_PYTHON_ONLY=ON: only the core and its Python extension
#     surfacegeodesics._core (Python/), no VTK or ParaView; what
#     `pip install .` (pyproject.toml, scikit-build-core) builds.
cmake_minimum_required(VERSION 3.16)
project(SurfaceGeodesics VERSION 1.0.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries (required for Python and the plugin)" ON)
option(SURFACEGEODESICS_BUILD_PLUGIN "Build the ParaView plugin (needs ParaView)" ON)
option(BUILD_TESTING "Build the tests" ON)
option(SURFACEGEODESICS_PYTHON_ONLY
  "Build only the VTK-free core and its Python extension (the pip package)" OFF)

if (SURFACEGEODESICS_PYTHON_ONLY)
  # The pip wheel: VTK comes from the vtk wheel at run time, which ships no
  # headers, so nothing here may look for VTK or ParaView.
  add_subdirectory(Filters/Core)
  add_subdirectory(Python)
  return()
endif ()

get_filename_component(_surfacegeodesics_default_data "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(SURFACEGEODESICS_SHARED_DATA_DIR "${_surfacegeodesics_default_data}" CACHE PATH
  "Optional directory of real meshes (meshes/*.obj, reference/*.csv); tests skip when absent")
# The interpreter the Python tests run: Debian's VTK/ParaView Python modules
# are built for the system Python, not for whatever `python3` is on PATH.
set(SURFACEGEODESICS_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
  "Python interpreter that can `import vtkmodules` (runs the Python tests)")
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS "${SURFACEGEODESICS_PYTHON_EXECUTABLE}")
  # Make VTK's find_package(Python3) pick the same interpreter.
  set(Python3_EXECUTABLE "${SURFACEGEODESICS_PYTHON_EXECUTABLE}")
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

if (SURFACEGEODESICS_BUILD_PLUGIN)
  find_package(ParaView REQUIRED)
  if (NOT PARAVIEW_USE_PYTHON)
    message(FATAL_ERROR "SurfaceGeodesics needs a ParaView built with Python.")
  endif ()
else ()
  find_package(VTK REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeneral FiltersGeometry
    FiltersSources ImagingCore IOXML IOGeometry IOLegacy IOPLY ParallelCore Python WrappingPythonCore)
  if (NOT VTK_PYTHON_VERSION)
    message(FATAL_ERROR "The VTK at ${VTK_DIR} was built without Python.")
  endif ()
endif ()
message(STATUS "SurfaceGeodesics: VTK ${VTK_VERSION}, plugin ${SURFACEGEODESICS_BUILD_PLUGIN}")

enable_testing()
if (BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif ()

# The core first: the VTK module links it (a static, position-independent
# library), and it must exist as a target before the module is scanned.
add_subdirectory(Filters/Core)

# The VTK module, built the same way in both configurations; the plugin
# (below) then wraps the already built module for the client/server layer.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Geodesic/vtk.module"
  REQUEST_MODULES   SurfaceGeodesics::FiltersGeodesic
  PROVIDES_MODULES  surfacegeodesics_modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES             ${surfacegeodesics_modules}
  INSTALL_EXPORT      SurfaceGeodesics
  INSTALL_HEADERS     OFF
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/SurfaceGeodesics")

# Python wrapping: <build>/lib/python3.X/site-packages/surfacegeodesics, put
# that directory on PYTHONPATH (the tests do it) and
# `from surfacegeodesics import vtkSurfaceGeodesicPath` works in
# /usr/bin/python3 and pvpython.
vtk_module_python_default_destination(SURFACEGEODESICS_PYTHON_DESTINATION)
vtk_module_wrap_python(
  MODULES             ${surfacegeodesics_modules}
  TARGET              SurfaceGeodesics::Python
  WRAPPED_MODULES     surfacegeodesics_wrapped_modules
  PYTHON_PACKAGE      surfacegeodesics
  MODULE_DESTINATION  "${SURFACEGEODESICS_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)
set(SURFACEGEODESICS_PYTHONPATH "${CMAKE_BINARY_DIR}/${SURFACEGEODESICS_PYTHON_DESTINATION}")
# The package's Python files (Python/surfacegeodesics, shared with the pip
# package) go beside the wrapped module; its __init__ picks the compiled
# filter when it loads.
file(GLOB _surfacegeodesics_python_files CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/Python/surfacegeodesics/*.py")
foreach (_file IN LISTS _surfacegeodesics_python_files)
  get_filename_component(_name "${_file}" NAME)
  configure_file("${_file}" "${SURFACEGEODESICS_PYTHONPATH}/surfacegeodesics/${_name}" COPYONLY)
endforeach ()
install(
  FILES       ${_surfacegeodesics_python_files}
  DESTINATION "${SURFACEGEODESICS_PYTHON_DESTINATION}/surfacegeodesics"
  COMPONENT   python)

if (SURFACEGEODESICS_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  surfacegeodesics_plugins
    REQUIRES_MODULES  surfacegeodesics_plugin_required_modules
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  foreach (_module IN LISTS surfacegeodesics_plugin_required_modules)
    if (NOT TARGET "${_module}")
      message(FATAL_ERROR "The SurfaceGeodesics plugin needs the module ${_module}.")
    endif ()
  endforeach ()
  paraview_plugin_build(
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS              ${surfacegeodesics_plugins})
  # Where the tests (and users) find the plugin library.
  set(SURFACEGEODESICS_PLUGIN_FILE
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/SurfaceGeodesics/SurfaceGeodesics${CMAKE_SHARED_MODULE_SUFFIX}")
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

# Command-line tool, written separately (builds when present).
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Tools/geodesic-path/CMakeLists.txt")
  add_subdirectory(Tools/geodesic-path)
endif ()
# Regression check of a path against a baseline polyline (vtkGeodesicPathComparison).
add_subdirectory(Tools/geodesic-compare)
