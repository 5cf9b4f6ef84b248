# The VTK module SurfaceGeodesics::FiltersGeodesic: vtkSurfaceGeodesicPath,
# a vtkPolyDataAlgorithm over the VTK-free core (SurfaceGeodesics::Core).
set(classes
  vtkGeodesicPathComparison
  vtkSurfaceGeodesicPath)

# Internal helpers: not wrapped, not installed, keep core types out of the
# wrapped header.
set(private_sources
  vtkGeodesicPathComparisonGeometry.cxx
  vtkSurfaceGeodesicAnnotation.cxx
  vtkSurfaceGeodesicConversion.cxx
  vtkSurfaceGeodesicEndpoints.cxx
  vtkSurfaceGeodesicGather.cxx
  vtkSurfaceGeodesicOutputReuse.cxx
  vtkSurfaceGeodesicTopology.cxx)
set(private_headers
  vtkGeodesicPathComparisonGeometry.h
  vtkSurfaceGeodesicAnnotation.h
  vtkSurfaceGeodesicConversion.h
  vtkSurfaceGeodesicEndpoints.h
  vtkSurfaceGeodesicGather.h
  vtkSurfaceGeodesicOutputReuse.h
  vtkSurfaceGeodesicTopology.h)

vtk_module_add_module(SurfaceGeodesics::FiltersGeodesic
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})

if (NOT TARGET SurfaceGeodesics::Core)
  message(FATAL_ERROR
    "SurfaceGeodesics::Core is missing: add_subdirectory(Filters/Core) before scanning the module.")
endif ()
vtk_module_link(SurfaceGeodesics::FiltersGeodesic
  PRIVATE SurfaceGeodesics::Core)
# A symbol missing from the static core must fail this link, not the first
# `import surfacegeodesics` or LoadPlugin at run time.
if (CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  vtk_module_link_options(SurfaceGeodesics::FiltersGeodesic
    PRIVATE "-Wl,--no-undefined")
endif ()
