"""Conversions between VTK data and the core for the pure-Python filter: a
vtkPolyData surface (or any vtkDataSet's outer surface) into points and triangles, and a computed path into the
output polyline. They do what Filters/Geodesic/vtkSurfaceGeodesicConversion.cxx
does for the C++ filter (that file needs VTK's headers, which the vtk wheel
does not ship), in the same cell order, so both filters see the same mesh."""
import dataclasses

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkPointSet, vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter

from . import _core
from .vtk_arrays import OutputReuse


@dataclasses.dataclass
class SurfaceArrays:
    points: np.ndarray          # (N, 3) float64, all input points so that ids match
    triangles: np.ndarray       # (M, 3) int64
    triangle_cell: np.ndarray   # (M,) input cell id of each triangle
    n_verts: int = 0            # ignored vertex cells
    n_lines: int = 0            # ignored line cells
    fan_triangulated: int = 0   # polygons ear clipping refused (fan used)
    skipped_cells: int = 0      # polygons / strips with fewer than 3 points


def _cells(cell_array):
    """(offsets, connectivity) of a vtkCellArray as int64 numpy arrays."""
    offsets = vtk_to_numpy(cell_array.GetOffsetsArray()).astype(np.int64, copy=False)
    connectivity = vtk_to_numpy(cell_array.GetConnectivityArray()).astype(np.int64, copy=False)
    return offsets, connectivity


def _polygon_triangles(offsets, connectivity, first_cell, points, out):
    # The core's triangulation (geodesic/polygon_triangulation.h), the C++
    # filter's: vtkPolygon's ear cut gives other triangles in VTK 9.4+ than in 9.2.
    triangles, polygon, fanned, skipped = _core.triangulate_polygons(
        points, np.ascontiguousarray(offsets), np.ascontiguousarray(connectivity))
    out.fan_triangulated += fanned
    out.skipped_cells += skipped
    if len(triangles):
        out.triangles.append(triangles)
        out.triangle_cell.append(first_cell + polygon)


def _strip_triangles(offsets, connectivity, first_cell, out):
    for c in range(len(offsets) - 1):
        ids = connectivity[offsets[c]:offsets[c + 1]]
        n = len(ids)
        if n < 3:
            out.skipped_cells += 1
            continue
        k = np.arange(n - 2)
        # Alternate the winding like vtkTriangleStrip::Decompose.
        a = np.where(k % 2 == 0, ids[k], ids[k + 1])
        b = np.where(k % 2 == 0, ids[k + 1], ids[k])
        out.triangles.append(np.stack([a, b, ids[k + 2]], axis=1))
        out.triangle_cell.append(np.full(n - 2, first_cell + c, dtype=np.int64))


def convert_surface(polydata):
    """SurfaceArrays of a vtkPolyData; raises ValueError when it has no surface."""
    n_points = polydata.GetNumberOfPoints() if polydata else 0
    n_polys = polydata.GetNumberOfPolys() if polydata else 0
    n_strips = polydata.GetNumberOfStrips() if polydata else 0
    if n_points == 0 or n_polys + n_strips == 0:
        raise ValueError(_core.no_surface_message(n_points, n_polys, n_strips))
    points = vtk_to_numpy(polydata.GetPoints().GetData()).astype(np.float64)
    n_verts, n_lines = polydata.GetNumberOfVerts(), polydata.GetNumberOfLines()
    collected = SurfaceArrays(points, [], [], n_verts, n_lines)
    # Cell ids of vtkPolyData: verts, then lines, then polys, then strips.
    if n_polys:
        offsets, connectivity = _cells(polydata.GetPolys())
        _polygon_triangles(offsets, connectivity, n_verts + n_lines, points, collected)
    if n_strips:
        offsets, connectivity = _cells(polydata.GetStrips())
        _strip_triangles(offsets, connectivity, n_verts + n_lines + n_polys, collected)
    if not collected.triangles:
        raise ValueError("The input's %d polygons and strips all have fewer than 3 points: "
                         "there is no surface to follow." % (n_polys + n_strips))
    collected.triangles = np.ascontiguousarray(np.concatenate(collected.triangles), dtype=np.int64)
    collected.triangle_cell = np.concatenate(collected.triangle_cell)
    return collected


class Welding:
    """Welding of a surface's points (geodesic/point_welding.h, as
    vtkSurfaceGeodesicTopology.cxx applies it): within `tolerance` (relative
    to the box's diagonal) when `merge`, else exact coincidence only, to count
    it; `triangles` for the mesh (welded when `merged`), the input's own
    corners kept to name them."""

    def __init__(self, surface, merge, tolerance=0.0):
        representative, self.coincident = _core.weld_coincident_points(
            surface.points, float(tolerance) if merge else 0.0)
        self.merged = bool(merge)
        self.input_triangles = surface.triangles
        self.triangles = surface.triangles
        self.representative = None  # None: ids are the mesh's own
        if self.merged and self.coincident > 0:
            self.representative = representative
            self.triangles = _core.apply_welding(representative, surface.triangles)

    def input_corners(self, input_triangle, vertices):
        """The input's point ids of the corners `vertices` (mesh vertex ids,
        -1 unused; one row per path point) of input triangles
        `input_triangle` (SurfaceTopology::InputCorner)."""
        if self.representative is None:
            return vertices
        corners = self.input_triangles[input_triangle]            # (n, 3) input ids
        welded = self.representative[corners]                      # (n, 3) mesh ids
        match = welded[:, None, :] == vertices[:, :, None]         # (n, vertex, corner)
        found = match.any(axis=2)
        chosen = np.take_along_axis(corners, match.argmax(axis=2), axis=1)
        return np.where(vertices < 0, -1, np.where(found, chosen, vertices))


def _dataset_points(dataset):
    """All the points of a vtkDataSet as an (N, 3) float64 array."""
    # vtkPointSet's points; vtkImageData and vtkRectilinearGrid compute theirs
    # (before VTK 9.4 the latter has a GetPoints(vtkPoints) that fills one).
    points = dataset.GetPoints() if isinstance(dataset, vtkPointSet) else None
    if points is not None:
        return vtk_to_numpy(points.GetData()).astype(np.float64)
    return np.array([dataset.GetPoint(i) for i in range(dataset.GetNumberOfPoints())],
                    dtype=np.float64).reshape(-1, 3)


def convert_dataset(dataset):
    """convert_surface for any vtkDataSet (ConvertDataSet of the C++ filter):
    polydata as it is; other datasets through vtkDataSetSurfaceFilter, with
    the triangles' point and cell ids mapped back to the input's, and
    `points` holding all the input's points, so that ids keep their meaning."""
    if isinstance(dataset, vtkPolyData):
        return convert_surface(dataset)
    if dataset is None or dataset.GetNumberOfCells() == 0:
        raise ValueError("The input %s has %d points and no cells: there is no surface to follow."
                         % (dataset.GetClassName() if dataset else "dataset",
                            dataset.GetNumberOfPoints() if dataset else 0))
    surface_filter = vtkDataSetSurfaceFilter()
    surface_filter.SetInputData(dataset)
    surface_filter.PassThroughPointIdsOn()
    surface_filter.PassThroughCellIdsOn()
    surface_filter.Update()
    surface = surface_filter.GetOutput()
    try:
        collected = convert_surface(surface)
    except ValueError:
        raise ValueError("The outer surface of the input %s (%d cells) has no polygons: there is no "
                         "surface to follow." % (dataset.GetClassName(), dataset.GetNumberOfCells())) from None
    point_ids = surface.GetPointData().GetArray(surface_filter.GetOriginalPointIdsName())
    cell_ids = surface.GetCellData().GetArray(surface_filter.GetOriginalCellIdsName())
    if point_ids is None or cell_ids is None:
        raise ValueError("vtkDataSetSurfaceFilter did not pass the original point and cell ids through.")
    collected.triangles = np.ascontiguousarray(
        vtk_to_numpy(point_ids).astype(np.int64)[collected.triangles])
    collected.triangle_cell = vtk_to_numpy(cell_ids).astype(np.int64)[collected.triangle_cell]
    collected.points = _dataset_points(dataset)
    return collected


def empty_output(output, reuse=None):
    """Empties a vtkPolyData output as vtkDijkstraGraphGeodesicPath leaves it
    when there is no path (EmptyOutput in the C++ filter): an empty
    vtkPoints, not None, and an empty line cell array, from `reuse` (the
    filter's own for empty outputs: it empties them at the start of every
    update; new objects by default)."""
    reuse = reuse or OutputReuse()
    output.Initialize()
    output.SetPoints(reuse.points(np.zeros((0, 3))))
    output.SetLines(reuse.cells(np.zeros(1, dtype=np.int64), np.zeros(0, dtype=np.int64)))


def path_polydata(path, triangle_cell, split_legs, welding=None, output=None, reuse=None):
    """The filter's output for a surfacegeodesics.GeodesicPath: the polyline,
    its point arrays (vtkOriginalPointIds included) and field data (see
    vtkSurfaceGeodesicPath.h), made in `output` (an empty vtkPolyData, a new
    one by default), which it returns, with the objects of `reuse`
    (vtk_arrays.OutputReuse, the filter's for this output; new objects by
    default). With `welding`, edge and face points name their cell's own
    corner ids."""
    reuse = reuse or OutputReuse()
    n = len(path.points)
    starts = list(path.leg_starts) if split_legs else []
    if not starts or starts[0] != 0:
        starts.insert(0, 0)
    ends = starts[1:] + [n - 1]
    # Legs share their waypoint: leg i runs from starts[i] to ends[i] inclusive.
    if len(starts) == 1:  # one polyline (the common case, without a Python loop)
        connectivity, offsets = np.arange(n), np.array([0, n])
    else:
        connectivity = np.concatenate([np.arange(s, e + 1) for s, e in zip(starts, ends)])
        offsets = np.concatenate([[0], np.cumsum([e - s + 1 for s, e in zip(starts, ends)])])

    # Vertices keep their point id; edge and face points name the input cell.
    on_face = path.element_type != 0
    input_triangle = np.where(on_face, path.element_id, 0)
    element_id = np.where(on_face, triangle_cell[input_triangle], path.element_id)
    element_vertices = path.element_vertices
    if welding is not None and welding.representative is not None and len(element_vertices):
        element_vertices = np.where(on_face[:, None],
                                    welding.input_corners(input_triangle, element_vertices),
                                    element_vertices)
    if output is None:
        output = vtkPolyData()
    output.SetPoints(reuse.points(path.points))
    output.SetLines(reuse.cells(offsets, connectivity))
    pd = output.GetPointData()
    pd.AddArray(reuse.array(vtkDoubleArray, path.arc_length, "ArcLength"))
    pd.AddArray(reuse.array(vtkIntArray, path.element_type, "ElementType"))
    pd.AddArray(reuse.array(vtkIdTypeArray, element_id, "ElementId"))
    pd.AddArray(reuse.array(vtkIdTypeArray, element_vertices, "ElementVertices"))
    pd.AddArray(reuse.array(vtkDoubleArray, path.weights, "ParametricCoordinates"))
    pd.AddArray(reuse.array(vtkIdTypeArray, path.original_point_ids, "vtkOriginalPointIds"))
    pd.SetActiveScalars("ArcLength")

    fd = output.GetFieldData()
    fd.AddArray(reuse.value(vtkDoubleArray, path.length, "GeodesicLength"))
    fd.AddArray(reuse.value(vtkDoubleArray, path.initial_length, "InitialPathLength"))
    fd.AddArray(reuse.value(vtkIntArray, path.iterations, "Iterations"))
    fd.AddArray(reuse.value(vtkIntArray, 1 if path.locally_shortest else 0, "LocallyShortest"))
    fd.AddArray(reuse.value(vtkIntArray, 1 if path.globally_shortest else 0, "GloballyShortest"))
    return output
