"""PyVista: geodesic_path / geodesic_distance, shaped like PyVista's own
edge-only PolyData.geodesic() / geodesic_distance() (vtkDijkstraGraphGeodesicPath)
so that switching is a one-line change:

    path = mesh.geodesic(0, 500)                          # PyVista: along edges
    path = surfacegeodesics.geodesic_path(mesh, 0, 500)   # across faces

Start and end are vertex ids (IndexError when out of range, as PyVista
raises) or points (x, y, z), projected to the surface. The result is ordered
from start to end (keep_order=False: from end to start, as PyVista's) and
carries the filter's point and field arrays, vtkOriginalPointIds among them
(the input point id where a path point is a vertex; -1 where it crosses a
face or an edge, which PyVista's edge paths never do). start == end gives a
one-point path of length 0. Other errors raise ValueError with the filter's
sentence. Each call builds the topology; for many queries on one mesh keep a
vtkSurfaceGeodesicPath or a GeodesicMesh.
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


def _run(mesh, start_vertex, end_vertex, progress_bar, use_scalar_weights=False,
         max_iterations=10000, convergence_tolerance=0.0, initial_path=False):
    if not isinstance(mesh, pyvista.PolyData):
        raise TypeError("geodesic_path needs a pyvista.PolyData surface; got %s (use "
                        "extract_surface() first)." % type(mesh).__name__)
    if use_scalar_weights:
        raise ValueError("use_scalar_weights=True is not supported: surfacegeodesics computes "
                         "the geodesic of the surface's own metric, not paths weighted by point "
                         "scalars (PyVista's mesh.geodesic(..., use_scalar_weights=True) does that "
                         "along edges).")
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


def _reverse(path):
    """path from its end to its start, in place: the points and every point
    array reversed, ArcLength measured from the new first point (exactly 0
    there and GeodesicLength at the last)."""
    if path.n_points < 2:
        return
    path.points[:] = path.points[::-1].copy()
    for name in path.point_data.keys():
        values = path.point_data[name]
        values[:] = values[::-1].copy()
    arc = path.point_data["ArcLength"]
    arc[:] = path.field_data["GeodesicLength"][0] - arc


def geodesic_path(mesh, start_vertex, end_vertex, inplace=False, keep_order=True,
                  use_scalar_weights=False, progress_bar=False, **options):
    """The geodesic between two vertex ids (or points) of a PolyData surface,
    as a PolyData polyline with the point arrays ArcLength, ElementType,
    ElementId, ElementVertices, ParametricCoordinates, vtkOriginalPointIds
    and the field data GeodesicLength, InitialPathLength, Iterations,
    LocallyShortest, GloballyShortest.

    PyVista's arguments: keep_order (default True) runs the path from start
    to end; False from end to start, as PyVista's vtkDijkstraGraphGeodesicPath
    returns it. inplace replaces mesh by the path. use_scalar_weights=True
    raises ValueError (weighted paths are not supported).
    options: max_iterations, convergence_tolerance, initial_path (the
    shortest edge path instead)."""
    path = _run(mesh, start_vertex, end_vertex, progress_bar, use_scalar_weights, **options)
    if not keep_order:
        _reverse(path)
    if inplace:
        mesh.copy_from(path, deep=False)
        return mesh
    return path


def geodesic_distance(mesh, start_vertex, end_vertex, use_scalar_weights=False, progress_bar=False,
                      **options):
    """Length of the geodesic between two vertex ids (or points); 0.0 when
    they are the same point. use_scalar_weights as in geodesic_path."""
    path = _run(mesh, start_vertex, end_vertex, progress_bar, use_scalar_weights, **options)
    return float(path.field_data["GeodesicLength"][0])
