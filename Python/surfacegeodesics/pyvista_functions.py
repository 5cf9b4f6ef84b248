"""PyVista: geodesic_path / geodesic_distance, shaped like PyVista's own
edge-only PolyData.geodesic() / geodesic_distance() (vtkDijkstraGraphGeodesicPath)
so that switching is a one-line change:

    path = mesh.geodesic(0, 500)                          # PyVista: along edges
    path = surfacegeodesics.geodesic_path(mesh, 0, 500)   # across faces

Start and end are vertex ids (IndexError when out of range, as PyVista
raises) or points (x, y, z), projected to the surface. The result is ordered
from start to end and carries the filter's point and field arrays. Other
errors raise ValueError with the filter's sentence. Each call builds the
topology; for many queries on one mesh keep a vtkSurfaceGeodesicPath or a
GeodesicMesh.
"""
import warnings

import pyvista
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand

from .mesh import as_point, is_vertex_id
from .vtk_filter import vtkSurfaceGeodesicPath

try:  # PyVista's progress bar for a VTK algorithm (where it lives since 0.32)
    from pyvista.core.filters import _update_alg
except ImportError:  # pragma: no cover - older layouts
    from pyvista.core.filters.data_set import _update_alg


def _vertex_or_point(mesh, value):
    """A vertex id checked like PyVista's geodesic(), or a point as a tuple."""
    if is_vertex_id(value):
        if not 0 <= value < mesh.n_points:
            raise IndexError("Invalid point indices.")
        return int(value)
    point = as_point(value)
    if point is None:
        raise TypeError("%r is neither a point id (an integer) nor a point (x, y, z): give one of them."
                        % (value,))
    return point


def _run(mesh, start_vertex, end_vertex, progress_bar, max_iterations=10000,
         convergence_tolerance=0.0, initial_path=False):
    if not isinstance(mesh, pyvista.PolyData):
        raise TypeError("geodesic_path needs a pyvista.PolyData surface; got %s (use "
                        "extract_surface() first)." % type(mesh).__name__)
    start = _vertex_or_point(mesh, start_vertex)
    end = _vertex_or_point(mesh, end_vertex)
    algorithm = vtkSurfaceGeodesicPath()
    algorithm.SetInputData(mesh)
    if isinstance(start, int) and isinstance(end, int):
        algorithm.SetStartVertex(start)
        algorithm.SetEndVertex(end)
    else:  # a vertex next to a point: its position, which projects onto that vertex
        algorithm.UseCoordinatesOn()
        algorithm.SetStartPoint(mesh.points[start] if isinstance(start, int) else start)
        algorithm.SetEndPoint(mesh.points[end] if isinstance(end, int) else end)
    algorithm.SetMaximumIterations(max_iterations)
    algorithm.SetConvergenceTolerance(convergence_tolerance)
    algorithm.SetOutputInitialPath(initial_path)
    # Raised below instead of printed by VTK; the warnings (degenerate
    # triangles, non-manifold edges, a path not relaxed to the end) as Python
    # warnings, which PyVista's own output window would swallow.
    algorithm.AddObserver(vtkCommand.ErrorEvent, lambda *_: None)
    reported = []

    def on_warning(caller, event, text):
        reported.append(text.strip().split("): ", 1)[-1].strip())
    on_warning.CallDataType = VTK_STRING
    algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)
    _update_alg(algorithm, progress_bar=progress_bar, message="Calculating the Geodesic Path")
    for message in reported:
        warnings.warn(message, RuntimeWarning, stacklevel=3)
    if algorithm.last_error:
        raise ValueError(algorithm.last_error)
    return pyvista.wrap(algorithm.GetOutput())


def geodesic_path(mesh, start_vertex, end_vertex, inplace=False, keep_order=True,
                  progress_bar=False, **options):
    """The geodesic between two vertex ids (or points) of a PolyData surface,
    as a PolyData polyline with the point arrays ArcLength, ElementType,
    ElementId, ElementVertices, ParametricCoordinates and the field data
    GeodesicLength, InitialPathLength, Iterations, LocallyShortest.

    keep_order is accepted for PyVista's signature: the path always runs
    from start to end. inplace replaces mesh by the path, as PyVista does.
    options: max_iterations, convergence_tolerance, initial_path (the
    shortest edge path instead)."""
    del keep_order  # always ordered from start to end
    path = _run(mesh, start_vertex, end_vertex, progress_bar, **options)
    if inplace:
        mesh.copy_from(path, deep=False)
        return mesh
    return path


def geodesic_distance(mesh, start_vertex, end_vertex, progress_bar=False, **options):
    """Length of the geodesic between two vertex ids (or points)."""
    path = _run(mesh, start_vertex, end_vertex, progress_bar, **options)
    return float(path.field_data["GeodesicLength"][0])
