# The VTK module SurfaceGeodesics::FiltersGeodesic: vtkSurfaceGeodesicPath,
# a vtkPolyDataAlgorithm over the VTK-free core (SurfaceGeodesics::Core).
set(classes
  vtkSurfaceGeodesicPath)

# Internal helpers: not wrapped, not installed, keep core types out of the
# wrapped header.
set(private_sources
  vtkSurfaceGeodesicMesh.cxx)
set(private_headers
  vtkSurfaceGeodesicMesh.h)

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
