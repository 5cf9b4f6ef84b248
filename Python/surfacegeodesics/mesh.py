"""The numpy API: a triangle mesh built once, geodesic paths queried many times.

    mesh = GeodesicMesh(points, faces)          # (N, 3) and (M, 3), or a flat cell array of polygons
    path = mesh.path(0, 500)                    # vertex ids ...
    path = mesh.path((0.5, 0, 0), (0, 0, 0.5))  # ... or points, projected to the surface
    path.length, path.points, path.arc_length, path.locally_shortest

Bad input raises ValueError with the sentences of the C++ filter (they come
from the same code, geodesic/front_end.h).
"""
import dataclasses
import numbers
import warnings

import numpy as np

from . import _core

# The C++ filter's limits (vtkSetClampMacro of MaximumIterations / ConvergenceTolerance).
INT_MAX = 2**31 - 1  # VTK_INT_MAX: the clamps of the C++ filter
MAX_ITERATIONS = INT_MAX


@dataclasses.dataclass
class GeodesicPath:
    """A path as arrays, one row per path point (see vtkSurfaceGeodesicPath.h).

    element_type: 0 vertex, 1 edge, 2 face. element_id: the vertex id, or for
    an edge or face point the row of `faces` of the face (or of a face
    containing the edge; its cell when `faces` is a flat cell array).
    element_vertices: 3 vertex ids (-1 unused), weights: their weights
    (point = sum of weights times vertex positions).
    leg_starts: index of the first point of each leg (a path from a point to
    itself is that one point, of length 0). globally_shortest:
    the global mode certified every leg as the shortest path between its
    ends. warnings: why the relaxation stopped early, why the global mode
    could not certify the path, if so (the filter's warnings).
    """

    points: np.ndarray
    element_type: np.ndarray
    element_id: np.ndarray
    element_vertices: np.ndarray
    weights: np.ndarray
    arc_length: np.ndarray
    leg_starts: np.ndarray
    length: float
    initial_length: float
    iterations: int
    locally_shortest: bool
    not_shortest_reason: str
    globally_shortest: bool
    not_globally_shortest_reason: str
    warnings: list = dataclasses.field(default_factory=list)

    def __len__(self):
        return len(self.points)

    @property
    def original_point_ids(self):
        """The vertex id where a path point is a vertex, -1 elsewhere (the
        filters' vtkOriginalPointIds array, PyVista's name)."""
        return np.where(self.element_type == 0, self.element_id, -1)


def is_vertex_id(value):
    """Whether value is a vertex id: an integer, Python's or numpy's of any
    kind, a 0-d integer array (np.array(5), what indexing some arrays gives)
    included; not a bool."""
    if isinstance(value, np.ndarray):
        return value.ndim == 0 and np.issubdtype(value.dtype, np.integer)
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def triangles_from_faces(faces, points):
    """((M, 3) vertex ids, the face of each triangle or None when faces are
    its rows) from an (M, 3) array or a flat VTK cell array ([n, id, ...],
    PyVista's faces), whose polygons are triangulated as the filters do
    (the core's ear clipping, geodesic/polygon_triangulation.h); also the
    count of polygons fanned because ear clipping refused them."""
    faces = np.asarray(faces)
    if faces.size and not np.issubdtype(faces.dtype, np.integer):
        raise ValueError("faces must hold integer vertex ids; got dtype %s." % faces.dtype)
    if faces.ndim == 2 and faces.shape[1] == 3:
        return np.ascontiguousarray(faces, dtype=np.int64), None, 0
    if faces.ndim != 1:
        raise ValueError("faces must be an (M, 3) array of vertex ids or a flat cell array; got shape %s."
                         % (faces.shape,))
    flat = faces.astype(np.int64, copy=False)
    if flat.size % 4 == 0 and np.all(flat[::4] == 3):
        return np.ascontiguousarray(flat.reshape(-1, 4)[:, 1:]), None, 0
    starts, position = [], 0
    while position < flat.size:
        size = int(flat[position])
        if size < 3 or position + 1 + size > flat.size:
            raise ValueError("faces as a flat cell array must be [n, n ids, n, n ids, ...] with n >= 3; "
                             "the cell at index %d is not." % position)
        starts.append(position)
        position += 1 + size
    starts = np.array(starts, dtype=np.int64)
    sizes = flat[starts]
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    connectivity = np.delete(flat, starts)
    triangles, face, fanned, _ = _core.triangulate_polygons(points, offsets, connectivity)
    return triangles, face, fanned


class GeodesicMesh:
    """The topology and solver of one triangle mesh, reused by every query."""

    def __init__(self, points, faces, warn=True, representative=None,
                 merge_tolerance=_core.DEFAULT_MERGE_TOLERANCE):
        """merge_tolerance: points closer than this fraction of the diagonal
        of the points' box are welded first, as the filters' MergeTolerance
        (the default 1e-10 welds copies that differ by rounding; 0: exactly
        equal points only; None: no welding); a welded point's id stands for
        its representative, the smallest id welded with it, which results
        name. representative (the filters' own welding, see
        vtk_surface.Welding; merge_tolerance is then not applied): the vertex
        each point id stands for in vertex-id waypoints."""
        points = np.ascontiguousarray(points, dtype=np.float64)
        if points.ndim != 2 or points.shape[1] != 3:
            raise ValueError("points must be an (N, 3) array of coordinates; got shape %s."
                             % (points.shape,))
        triangles, self._face_of_triangle, fanned = triangles_from_faces(faces, points)
        if len(triangles) == 0:
            raise ValueError(_core.no_surface_message(len(points), 0, 0))
        if representative is None and merge_tolerance is not None:
            welded, count = _core.weld_coincident_points(points, float(merge_tolerance))
            if count > 0:
                representative = welded
                triangles = _core.apply_welding(welded, triangles)
        self._mesh = _core.Mesh(points, triangles)
        if representative is not None:
            self._mesh.set_welding(np.ascontiguousarray(representative, dtype=np.int64))
        # Dropped degenerate triangles, non-manifold edges (warn=False: only kept here).
        self.warnings = [_core.fanned_polygons_warning(fanned)] if fanned else []
        self.warnings += self._mesh.warnings
        for warning in self.warnings if warn else ():
            warnings.warn(warning, stacklevel=2)

    @property
    def n_points(self):
        return self._mesh.num_vertices

    @property
    def n_faces(self):
        """Faces of the mesh: degenerate triangles left out, and those next
        to a flat one split at its corners (docs/input-surfaces.md)."""
        return self._mesh.num_faces

    def default_endpoints(self):
        """Two vertex ids far apart on the largest connected piece (the
        filter's endpoints when none are set), or None without faces."""
        start, end = self._mesh.default_endpoints()
        return None if start < 0 else (start, end)

    def path(self, start, end, **options):
        """The geodesic from start to end, each a vertex id or a point (x, y, z);
        start == end gives that one point (length 0)."""
        start_label = "StartVertex" if is_vertex_id(start) else "StartPoint"
        end_label = "EndVertex" if is_vertex_id(end) else "EndPoint"
        return self.compute([(start_label, start), (end_label, end)],
                            start_label + "/" + end_label, **options)

    def path_through(self, waypoints, closed_loop=False, **options):
        """The geodesic through waypoints in order: vertex ids, points, or a mix
        (a waypoint equal to the one before it is skipped); closed_loop
        returns to the first."""
        items = list(waypoints)
        if items and all(is_vertex_id(w) for w in items):
            labelled, source = [("WaypointIds[%d]" % i, w) for i, w in enumerate(items)], "WaypointIds"
        else:
            labelled = [("WaypointIds[%d]" % i if is_vertex_id(w) else "Waypoints point %d" % i, w)
                        for i, w in enumerate(items)]
            source = "Waypoints"
        return self.compute(labelled, source, closed_loop=closed_loop, **options)

    def distance(self, start, end, **options):
        """Length of the geodesic from start to end."""
        return self.path(start, end, **options).length

    def compute(self, waypoints, source, closed_loop=False, global_=True, max_iterations=10000,
                convergence_tolerance=0.0, initial_path=False, progress=None, warn=True, threads=0):
        """The general query: waypoints as (name, vertex id or point) pairs,
        named as errors call them ("StartVertex", "Waypoints point 2"), and
        `source` naming them all ("StartVertex/EndVertex", "Waypoints").
        global_ (default True, as the C++ filter's Global): make every leg
        the globally shortest path and certify it; False: the local
        geodesic of the relaxation only (faster).
        progress(fraction) is called during long work; returning False (or
        another false value; None, a callback that returns nothing, goes on)
        cancels with a ValueError that says so; it is called on this thread
        only. Queries on one GeodesicMesh from several Python threads run one
        at a time. threads: the legs of a path with several legs run in
        parallel on this many threads, and with two threads or more per leg
        each leg computes its two start paths at once (0, the default: all
        cores; 1: no thread started; the path is the same whatever the
        number). Returns a GeodesicPath,
        whose `warnings` the filter would report (warn: also warnings.warn
        them)."""
        max_iterations = min(max(int(max_iterations), 0), MAX_ITERATIONS)
        convergence_tolerance = min(max(float(convergence_tolerance), 0.0), 1.0)
        items = [_waypoint(label, value) for label, value in waypoints]
        keep_going = None
        if progress is not None:
            def keep_going(fraction):
                answer = progress(fraction)
                return answer is None or bool(answer)
        result = self._mesh.compute(items, source, bool(closed_loop), not initial_path, bool(global_),
                                    max_iterations, convergence_tolerance, keep_going,
                                    min(max(int(threads), 0), INT_MAX))
        messages = [m for m in (result["warning"], result["global_warning"]) if m]
        for message in messages if warn else ():
            warnings.warn(message, RuntimeWarning, stacklevel=2)
        if "error" in result:  # cancelled by progress
            error = ValueError(result["error"])
            error.cancelled = True
            raise error
        element_id = result["element"]
        if self._face_of_triangle is not None and len(element_id):
            # Edge and face points name the polygon (cell) of their triangle.
            on_face = result["element_type"] != 0
            element_id = np.where(on_face, self._face_of_triangle[np.where(on_face, element_id, 0)],
                                  element_id)
        return GeodesicPath(
            points=result["points"], element_type=result["element_type"],
            element_id=element_id, element_vertices=result["element_vertices"],
            weights=result["weights"], arc_length=result["arc_length"],
            leg_starts=result["leg_starts"], length=result["length"],
            initial_length=result["initial_length"], iterations=result["iterations"],
            locally_shortest=result["locally_shortest"],
            not_shortest_reason=result["not_shortest_reason"],
            globally_shortest=result["globally_shortest"],
            not_globally_shortest_reason=result["not_globally_shortest_reason"],
            warnings=messages)


def _waypoint(label, value):
    """(label, is a coordinate, vertex id, coordinate) for the extension."""
    if is_vertex_id(value):
        if not -2 ** 63 <= int(value) < 2 ** 63:
            raise ValueError("%s = %d is not a point id of the mesh." % (label, value))
        return (label, False, int(value), (0.0, 0.0, 0.0))
    coordinate = as_point(value)
    if coordinate is None:
        raise ValueError("%s = %r is neither a vertex id nor a point (x, y, z): give one of them."
                         % (label, value))
    return (label, True, -1, coordinate)


def as_point(value):
    """value as a point (x, y, z) of floats (from any sequence or array of 3
    numbers, a (1, 3) row included), or None when it is not one."""
    if isinstance(value, (str, bool)):
        return None
    try:
        coordinate = np.asarray(value, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        return None
    return tuple(float(c) for c in coordinate) if coordinate.shape == (3,) else None
