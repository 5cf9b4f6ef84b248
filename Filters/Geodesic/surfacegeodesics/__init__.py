"""SurfaceGeodesics: exact locally-shortest geodesic paths on triangle meshes.

    from surfacegeodesics import vtkSurfaceGeodesicPath

works in any Python that can import VTK's ``vtkmodules`` (``/usr/bin/python3``
on Debian, ``pvpython``, ``pvbatch``) once this package's directory is on
``PYTHONPATH``.
"""

# The wrapped filter derives from vtkPolyDataAlgorithm: VTK's Python modules
# of its base classes must be loaded before the compiled module.
from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkCommonExecutionModel  # noqa: F401

from .SurfaceGeodesicsFilters import vtkGeodesicPathComparison, vtkSurfaceGeodesicPath

__all__ = ["vtkGeodesicPathComparison", "vtkSurfaceGeodesicPath"]
