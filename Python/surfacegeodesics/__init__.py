"""SurfaceGeodesics: exact shortest geodesic paths on triangle meshes, certified.

    from surfacegeodesics import vtkSurfaceGeodesicPath

One package for two installations:

- the CMake build against a system VTK/ParaView (Debian's) puts the compiled
  VTK module SurfaceGeodesicsFilters in this package: vtkSurfaceGeodesicPath
  and vtkGeodesicPathComparison are then the C++ classes;
- `pip install .` (for VTK from pip, PyVista, ParaView's Python plugins)
  ships the core as the extension `_core` and no compiled VTK module, or one
  built for another VTK fails to load: vtkSurfaceGeodesicPath is then the
  pure-Python filter of vtk_filter.py, with the same properties and output.

IMPLEMENTATION says which ("compiled" or "python"; None without VTK);
SURFACEGEODESICS_IMPLEMENTATION=python in the environment forces the Python
filter. The numpy API (GeodesicMesh, GeodesicPath) and the PyVista functions
(geodesic_path, geodesic_distance) need `_core`, i.e. the pip package.
"""
import importlib
import os

__version__ = "1.0.0"


def _load_vtk_classes():
    """The compiled VTK module when it loads with this VTK, else the Python filter."""
    if os.environ.get("SURFACEGEODESICS_IMPLEMENTATION", "") != "python":
        try:
            # The wrapped classes derive from VTK classes whose Python modules
            # must be loaded first.
            from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkCommonExecutionModel  # noqa: F401
            from .SurfaceGeodesicsFilters import vtkGeodesicPathComparison, vtkSurfaceGeodesicPath
            return "compiled", {"vtkSurfaceGeodesicPath": vtkSurfaceGeodesicPath,
                                "vtkGeodesicPathComparison": vtkGeodesicPathComparison}
        except ImportError:  # not built here, or built for another VTK
            pass
    try:
        from .vtk_filter import vtkSurfaceGeodesicPath
    except ModuleNotFoundError as error:  # no VTK at all: the numpy API still works
        if error.name != "vtkmodules" and not (error.name or "").startswith("vtkmodules."):
            raise
        return None, {}
    return "python", {"vtkSurfaceGeodesicPath": vtkSurfaceGeodesicPath}


IMPLEMENTATION, _vtk_classes = _load_vtk_classes()
globals().update(_vtk_classes)

# Loaded on first use: they need the extension _core (the pip package).
_LAZY = {
    "GeodesicMesh": "mesh", "GeodesicPath": "mesh",
    "geodesic_path": "pyvista_functions", "geodesic_distance": "pyvista_functions",
}


def __getattr__(name):
    if name in _LAZY:
        return getattr(importlib.import_module("." + _LAZY[name], __name__), name)
    if name == "vtkGeodesicPathComparison":
        raise AttributeError("vtkGeodesicPathComparison is in the compiled VTK module only (the CMake "
                             "build), not in the pip package")
    raise AttributeError("module %r has no attribute %r" % (__name__, name))


__all__ = sorted(list(_vtk_classes) + list(_LAZY) + ["IMPLEMENTATION"])
