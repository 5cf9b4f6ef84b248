"""The inputs on which the pip package's filter is compared with the C++
filter: the baseline cases (Testing/Baselines/cases.json), paths between
picked corners and vertex ids on every mesh of Data/, hand-made quad, strip
and mixed-cell grids, and bad inputs. Both sides import this file: the
reference run in /usr/bin/python3 with the compiled module
(cxx_reference.py) and the tests in a pip virtual environment, so that they
configure the filters the same way.
"""
import glob
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Baselines"))
import baseline_cases  # noqa: E402

DATA_DIR = os.path.join(ROOT, "Data")
POINT_ARRAYS = ("ArcLength", "ElementType", "ElementId", "ElementVertices", "ParametricCoordinates",
                "vtkOriginalPointIds")
FIELD_ARRAYS = ("GeodesicLength", "InitialPathLength", "Iterations", "LocallyShortest", "GloballyShortest")


def _grid_points(nx, ny):
    x, y = np.meshgrid(np.linspace(-1, 1, nx), np.linspace(-1, 1, ny))
    z = 0.2 * np.sin(2 * x) * np.cos(3 * y)
    return np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)


def _polydata(points, polys=(), strips=(), verts=(), lines=()):
    data = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetDataTypeToDouble()
    for p in points:
        vtk_points.InsertNextPoint(*p)
    data.SetPoints(vtk_points)
    for cells, setter in ((verts, data.SetVerts), (lines, data.SetLines), (polys, data.SetPolys),
                          (strips, data.SetStrips)):
        if len(cells):
            array = vtkCellArray()
            for cell in cells:
                array.InsertNextCell(len(cell))
                for i in cell:
                    array.InsertCellPoint(int(i))
            setter(array)
    return data


def grid_quads(nx=13, ny=9):
    """Quads, and one hexagon (two quads merged) that the ear cut splits."""
    quads = [[j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i]
             for j in range(ny - 1) for i in range(nx - 1)]
    first, second = quads[20], quads[21]
    quads[20] = [first[0], first[1], second[1], second[2], first[2], first[3]]
    del quads[21]
    return _polydata(_grid_points(nx, ny), polys=quads)


def grid_strips(nx=13, ny=9):
    strips = [[v for i in range(nx) for v in ((j + 1) * nx + i, j * nx + i)] for j in range(ny - 1)]
    return _polydata(_grid_points(nx, ny), strips=strips)


def grid_mixed(nx=13, ny=9):
    """Vertex and line cells (ignored, with a warning), triangles and quads:
    cell ids of faces come after the verts and lines."""
    half = (ny - 1) // 2
    polys = [cell for j in range(half) for i in range(nx - 1) for cell in (
        [j * nx + i, j * nx + i + 1, (j + 1) * nx + i], [j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i])]
    polys += [[j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i]
              for j in range(half, ny - 1) for i in range(nx - 1)]
    return _polydata(_grid_points(nx, ny), polys=polys, verts=[[0], [5]], lines=[[1, 2, 3]])


def _soup(points, triangles):
    """Every triangle corner its own point, as OBJ, glTF and STL pipelines give."""
    points = np.asarray(points, dtype=np.float64)[np.asarray(triangles).ravel()]
    return _polydata(points, polys=np.arange(len(points)).reshape(-1, 3))


def cube_soup():
    """The unit cube's 12 triangles, 36 points (each corner shared by 3 to 6 of them)."""
    corners = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return _soup(corners, [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])


SPOT_OBJ = os.path.join(ROOT, "..", "shared", "data", "meshes", "spot.obj")
SPOT_END = 3001 if os.path.exists(SPOT_OBJ) else 301  # a vertex id far from 0


def spot_soup():
    """spot.obj (vtkOBJReader: its points split along the texture seams) as a
    full soup; without the file, a soup of a bumpy grid."""
    if not os.path.exists(SPOT_OBJ):
        nx, ny = 13, 9
        cells = [t for j in range(ny - 1) for i in range(nx - 1) for t in (
            (j * nx + i, j * nx + i + 1, (j + 1) * nx + i), (j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i))]
        return _soup(_grid_points(nx, ny), cells)
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    reader = vtkOBJReader()
    reader.SetFileName(SPOT_OBJ)
    reader.Update()
    mesh = reader.GetOutput()
    # As float32: VTK versions parse the file's decimals as float or as double.
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float32)
    offsets, connectivity = (vtk_to_numpy(a) for a in (mesh.GetPolys().GetOffsetsArray(),
                                                        mesh.GetPolys().GetConnectivityArray()))
    assert np.all(np.diff(offsets) == 3), "spot.obj is triangulated"
    return _soup(points, connectivity.reshape(-1, 3))


MIRROR_NX, MIRROR_NY = 7, 6  # vertex columns (x = -3 .. 3) and rows (y = 0 .. 5)


def mirror_polygons_cells():
    """(points, polygons) of a surface mirror-symmetric across x = 0: quads,
    hexagons (two quads merged) and pentagons (a quad and half a quad, with a
    corner straight in the plane), non-planar on a bump at the centre, so
    that every polygon's triangles matter. A path between the two ends of the
    mirror line goes round the bump by one side or the other at the same
    length: which one depends on the triangles alone."""
    nx, ny = MIRROR_NX, MIRROR_NY
    x, y = np.meshgrid(np.arange(nx) - (nx - 1) / 2.0, np.arange(ny, dtype=float))
    z = 1.2 * np.exp(-(x ** 2 + (y - 2.5) ** 2) / 1.5) + 0.05 * y * np.cos(x)
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)

    def v(i, j):
        return j * nx + i

    def quad(i, j):
        return [v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)]

    left = []  # cells of columns 0-2 (x < 0)
    for j in range(ny - 1):
        kind = ("quads", "hexagons", "pentagons", "quads", "pentagons")[j]
        if kind == "quads":
            left += [quad(i, j) for i in range(3)]
        elif kind == "hexagons":
            left.append([v(0, j), v(1, j), v(2, j), v(2, j + 1), v(1, j + 1), v(0, j + 1)])
        else:  # quad 1 cut along (1, j)-(2, j + 1), each half merged with its neighbour
            left.append([v(0, j), v(1, j), v(2, j + 1), v(1, j + 1), v(0, j + 1)])
            left.append([v(1, j), v(2, j), v(3, j), v(3, j + 1), v(2, j + 1)])
    # The hexagon row's middle hexagon, its own mirror image.
    middle = [[v(2, 1), v(3, 1), v(4, 1), v(4, 2), v(3, 2), v(2, 2)]]

    def mirrored(cell):  # x -> -x, corners reversed to keep the winding
        return [(c // nx) * nx + (nx - 1 - c % nx) for c in reversed(cell)]

    right = [mirrored(cell) for cell in left]
    return points, left + middle + right


def mirror_polygons():
    points, polygons = mirror_polygons_cells()
    return _polydata(points, polys=polygons)


GRIDS = {"grid_quads": grid_quads, "grid_strips": grid_strips, "grid_mixed": grid_mixed}
# The mirror-symmetric polygon surface, with its own cases (mirror_cases).
POLYGON_MESHES = {"mirror_polygons": mirror_polygons}
SOUPS = {"cube_soup": cube_soup, "spot_soup": spot_soup}


def image_block():
    """A vtkImageData of 5 x 4 x 3 points (voxels): its outer surface, quads."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    image = vtkImageData()
    image.SetDimensions(5, 4, 3)
    image.SetSpacing(0.5, 0.7, 0.4)
    image.SetOrigin(-1, 0, 0.3)
    return image


def tet_block():
    """The image block as an unstructured grid of tetrahedra."""
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    tets = vtkDataSetTriangleFilter()
    tets.SetInputData(image_block())
    tets.Update()
    return tets.GetOutput()


def _grid_without_cells():
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    grid = vtkUnstructuredGrid()
    grid.SetPoints(_polydata([(0, 0, 0), (1, 0, 0)]).GetPoints())
    return grid


def _grid_of_lines():
    from vtkmodules.vtkCommonDataModel import VTK_LINE, vtkUnstructuredGrid
    grid = _grid_without_cells()
    grid.InsertNextCell(VTK_LINE, 2, [0, 1])
    return grid


# Datasets other than polydata: the filter follows their outer surface.
DATASETS = {"image_block": image_block, "tet_block": tet_block}


def mirror_cases():
    """Paths on mirror_polygons: between the two ends of the mirror line (round
    the bump by one side), between mirror-image corners, from coordinates,
    and a loop through waypoints on both sides."""
    top = MIRROR_NX * MIRROR_NY - 1
    middle = (MIRROR_NX - 1) // 2
    return [{"name": "mirror_polygons_axis", "mesh": "mirror_polygons", "start_vertex": middle,
             "end_vertex": top - middle},
            {"name": "mirror_polygons_corners", "mesh": "mirror_polygons", "start_vertex": 0, "end_vertex": top},
            {"name": "mirror_polygons_local", "mesh": "mirror_polygons", "start_vertex": middle,
             "end_vertex": top - middle, "global": False},
            {"name": "mirror_polygons_points", "mesh": "mirror_polygons", "start_point": [0.0, 0.1, 0.3],
             "end_point": [0.0, 4.9, 0.6]},
            {"name": "mirror_polygons_loop", "mesh": "mirror_polygons", "closed_loop": True,
             "waypoint_ids": [middle, 2 * MIRROR_NX + 1, top - middle, 3 * MIRROR_NX - 2]}]


def comparison_cases():
    """Every case as a dict in the format of cases.json (mesh: a Data/ file
    or a name of GRIDS)."""
    cases = list(baseline_cases.load_cases()[1])
    for path in sorted(glob.glob(os.path.join(DATA_DIR, "*.vtp"))):
        mesh = os.path.basename(path)
        data = baseline_cases.read_polydata(path)
        b = data.GetBounds()
        name = os.path.splitext(mesh)[0]
        cases.append({"name": "data_%s_corners" % name, "mesh": mesh,
                      "start_point": [b[0], b[2], b[4]], "end_point": [b[1], b[3], b[5]]})
        cases.append({"name": "data_%s_ids" % name, "mesh": mesh,
                      "start_vertex": 0, "end_vertex": data.GetNumberOfPoints() // 2})
    # The local mode (Global off) beside the default global one (and cases.json's terrain_picked_local).
    cases.append({"name": "sphere_waypoints_local", "mesh": "sphere.vtp", "global": False,
                  "waypoints": [[1.1, 0.2, 0.3], [0.1, 1.05, -0.4], [-0.6, 0.3, 0.9]]})
    # Relaxation stopped early: by the iteration cap, by the length tolerance.
    cases.append({"name": "terrain_capped", "mesh": "terrain.vtp", "start_vertex": 8085,
                  "end_vertex": 3630, "maximum_iterations": 2})
    cases.append({"name": "terrain_tolerance", "mesh": "terrain.vtp", "start_vertex": 8085,
                  "end_vertex": 3630, "convergence_tolerance": 0.01})
    for grid in GRIDS:
        cases.append({"name": grid + "_corners", "mesh": grid, "start_vertex": 0, "end_vertex": 13 * 9 - 1})
        cases.append({"name": grid + "_picked_loop", "mesh": grid, "closed_loop": True,
                      "waypoints": [[-0.7, -0.6, 0.5], [0.8, -0.1, 0.3], [0.1, 0.7, -0.4]],
                      "split_legs": True})
    cases += mirror_cases()
    # Triangle soups, welded (MergeCoincidentPoints, the default): vertex ids
    # that are duplicates, coordinates, waypoints across many faces.
    cases.append({"name": "cube_soup_ids", "mesh": "cube_soup", "start_vertex": 0, "end_vertex": 35})
    cases.append({"name": "cube_soup_duplicate_ids", "mesh": "cube_soup", "waypoint_ids": [13, 30, 7]})
    cases.append({"name": "cube_soup_points", "mesh": "cube_soup", "start_point": [0.1, 0.2, -0.1],
                  "end_point": [0.9, 1.1, 0.7]})
    cases.append({"name": "spot_soup_ids", "mesh": "spot_soup", "start_vertex": 0, "end_vertex": SPOT_END})
    cases.append({"name": "spot_soup_loop", "mesh": "spot_soup", "closed_loop": True, "split_legs": True,
                  "waypoints": [[0.3, -0.3, 0.0], [0.0, 0.2, 0.9], [-0.3, -0.4, 0.4]]})
    # start == end: one point; repeated waypoints: skipped.
    cases.append({"name": "grid_quads_start_equals_end", "mesh": "grid_quads", "start_vertex": 4,
                  "end_vertex": 4})
    cases.append({"name": "sphere_repeated_waypoint_ids", "mesh": "sphere.vtp",
                  "waypoint_ids": [0, 0, 20, 20, 20, 5], "split_legs": True})
    # The Length Annotation switched off (empty text), the Endpoints of an open path.
    cases.append({"name": "sphere_without_annotation", "mesh": "sphere.vtp", "start_vertex": 0,
                  "end_vertex": 20, "show_length_annotation": False})
    for dataset in DATASETS:
        cases.append({"name": dataset + "_ids", "mesh": dataset, "start_vertex": 0, "end_vertex": 59})
        cases.append({"name": dataset + "_middle_ids", "mesh": dataset, "waypoint_ids": [22, 7, 52]})
        cases.append({"name": dataset + "_points", "mesh": dataset, "start_point": [-1.1, 0.2, 0.5],
                      "end_point": [1.2, 2.0, 1.0]})
    return cases


def surface(case):
    made = dict(GRIDS, **POLYGON_MESHES, **SOUPS, **DATASETS)
    if case["mesh"] in made:
        return made[case["mesh"]]()
    return baseline_cases.read_polydata(baseline_cases.mesh_file(case))


def run(filter_class, case):
    """Runs the case through filter_class: (the filter, its output)."""
    geodesic = baseline_cases.configure_filter(filter_class(), case)
    if "show_length_annotation" in case:
        geodesic.SetShowLengthAnnotation(case["show_length_annotation"])
    if "merge_coincident_points" in case:
        geodesic.SetMergeCoincidentPoints(case["merge_coincident_points"])
    geodesic.SetInputData(surface(case))
    geodesic.Update()
    return geodesic, geodesic.GetOutput()


def output_arrays(output):
    """The output as numpy arrays (points, cell sizes, point and field arrays)."""
    lines = output.GetLines()
    arrays = {"points": vtk_to_numpy(output.GetPoints().GetData()).copy() if output.GetPoints() else np.zeros((0, 3)),
              "cell_sizes": np.diff(vtk_to_numpy(lines.GetOffsetsArray())) if lines else np.zeros(0)}
    for name in POINT_ARRAYS:
        array = output.GetPointData().GetArray(name)
        arrays[name] = vtk_to_numpy(array).copy() if array else np.zeros(0)
    for name in FIELD_ARRAYS:
        array = output.GetFieldData().GetArray(name)
        arrays[name] = np.array([array.GetTuple1(0)]) if array else np.zeros(0)
    return arrays


def extra_outputs(geodesic):
    """The Length Annotation's text (port 1), the Endpoints' points, vertex
    cells and WaypointIndex (port 2)."""
    table = geodesic.GetOutputDataObject(1)
    column = table.GetColumnByName("Text") if table is not None else None
    markers = geodesic.GetOutputDataObject(2)
    index = markers.GetPointData().GetArray("WaypointIndex")
    return {"annotation": column.GetValue(0) if column is not None and column.GetNumberOfValues() else None,
            "marker_cells": markers.GetNumberOfVerts(),
            "markers": vtk_to_numpy(markers.GetPoints().GetData()).copy() if markers.GetPoints() else np.zeros((0, 3)),
            "WaypointIndex": vtk_to_numpy(index).copy() if index else np.zeros(0)}


class Messages:
    """The error and warning sentences a VTK object reports (without the
    "ERROR: In file, line N / class (address):" prefix, which differs)."""

    def __init__(self, obj):
        self.errors, self.warnings = [], []
        obj.AddObserver(vtkCommand.ErrorEvent, self._callback(self.errors))
        obj.AddObserver(vtkCommand.WarningEvent, self._callback(self.warnings))

    @staticmethod
    def _callback(store):
        def on_message(caller, event, text=None):
            store.append(text.strip().split("): ", 1)[-1].strip())
        on_message.CallDataType = VTK_STRING
        return on_message


def _two_triangles_apart():
    return _polydata([(0, 0, 0), (1, 0, 0), (0, 1, 0), (5, 0, 0), (6, 0, 0), (5, 1, 0), (9, 9, 9)],
                     polys=[[0, 1, 2], [3, 4, 5]])


def _degenerate():
    return _polydata([(0, 0, 0), (1, 0, 0), (2, 0, 0)], polys=[[0, 1, 2]])


def _lines_only():
    return _polydata([(0, 0, 0), (1, 0, 0)], lines=[[0, 1]])


def _no_points():
    return _polydata([])


def _quad_naming(missing_point):
    """A 3 x 3 grid of quads whose second quad names a point that does not exist."""
    return lambda: _polydata(_grid_points(3, 3), polys=[[0, 1, 4, 3], [1, 2, 5, missing_point]])


def _abort_on_progress(geodesic):
    """Cancels the run from its first progress report inside the path search."""
    def on_progress(caller, event):
        if caller.GetProgress() > 0.05:
            caller.AbortExecuteOn()
    geodesic.AddObserver(vtkCommand.ProgressEvent, on_progress)


# name: (surface, settings applied to the filter)
BAD_INPUTS = {
    "lines_only": (_lines_only, lambda f: (f.SetStartVertex(0), f.SetEndVertex(1))),
    "negative_vertex": (grid_quads, lambda f: (f.SetStartVertex(-5), f.SetEndVertex(1))),
    "unset_vertex": (grid_quads, lambda f: f.SetEndVertex(3)),
    "vertex_out_of_range": (grid_quads, lambda f: (f.AddWaypointId(0), f.AddWaypointId(5000))),
    "unreferenced_vertex": (_two_triangles_apart, lambda f: (f.SetStartVertex(0), f.SetEndVertex(6))),
    "different_components": (_two_triangles_apart, lambda f: (f.SetStartVertex(0), f.SetEndVertex(4))),
    "nan_waypoint": (grid_quads, lambda f: (f.AddWaypoint(1, 0, 0), f.AddWaypoint(0, math.nan, 0))),
    "infinite_start_point": (grid_quads, lambda f: (f.UseCoordinatesOn(), f.SetStartPoint(math.inf, 0, 0))),
    "single_waypoint_id": (grid_quads, lambda f: f.AddWaypointId(3)),
    # A polygon's point beyond the points, or negative: not ear cut (the C++ filter read its
    # coordinates and crashed), the core's sentence for the triangle.
    "quad_point_out_of_range": (_quad_naming(100000), lambda f: (f.SetStartVertex(0), f.SetEndVertex(4))),
    "quad_negative_point": (_quad_naming(-100000000), lambda f: (f.SetStartVertex(0), f.SetEndVertex(4))),
    # start == end is a one-point path (a comparison case); a loop needs two distinct points.
    "loop_through_one_point": (grid_quads, lambda f: (f.AddWaypointId(4), f.AddWaypointId(4),
                                                      f.ClosedLoopOn())),
    "all_degenerate": (_degenerate, lambda f: (f.SetStartVertex(0), f.SetEndVertex(2))),
    "empty_waypoints_input": (grid_quads, lambda f: f.SetWaypointsData(_no_points())),
    "aborted": (grid_quads, lambda f: (f.SetStartVertex(0), f.SetEndVertex(116), _abort_on_progress(f))),
    "warnings_mixed_cells": (grid_mixed, lambda f: (f.SetStartVertex(0), f.SetEndVertex(100))),
    # Welding off: the soup falls apart into triangles, and the error says why.
    "soup_unwelded": (cube_soup, lambda f: (f.MergeCoincidentPointsOff(), f.SetStartVertex(0),
                                            f.SetEndVertex(35))),
    "spot_soup_unwelded": (spot_soup, lambda f: (f.MergeCoincidentPointsOff(), f.SetStartVertex(0),
                                                 f.SetEndVertex(SPOT_END))),
    # Datasets without a surface; an interior point (not on the outer surface).
    "dataset_without_cells": (_grid_without_cells, lambda f: (f.SetStartVertex(0), f.SetEndVertex(1))),
    "dataset_of_lines": (_grid_of_lines, lambda f: (f.SetStartVertex(0), f.SetEndVertex(1))),
    "dataset_interior_point": (image_block, lambda f: (f.SetStartVertex(0), f.SetEndVertex(26))),
    "unwelded_without_annotation": (cube_soup, lambda f: (f.MergeCoincidentPointsOff(), f.SetStartVertex(0),
                                                          f.SetEndVertex(35), f.ShowLengthAnnotationOff())),
    "soup_unwelded_bad_id": (cube_soup, lambda f: (f.MergeCoincidentPointsOff(), f.SetStartVertex(0),
                                                   f.SetEndVertex(99))),
}


def run_bad_input(filter_class, name):
    """(errors, warnings, the output's points, Length Annotation text) of a
    BAD_INPUTS case; the points as [whether GetPoints() is not None, their
    number, the number of line cells]."""
    make_surface, settings = BAD_INPUTS[name]
    geodesic = filter_class()
    messages = Messages(geodesic)
    geodesic.SetInputData(make_surface())
    settings(geodesic)
    geodesic.Update()
    output = geodesic.GetOutput()
    points = output.GetPoints()
    described = [points is not None, points.GetNumberOfPoints() if points else 0,
                 output.GetLines().GetNumberOfCells() if output.GetLines() else 0]
    return messages.errors, messages.warnings, described, extra_outputs(geodesic)["annotation"]


# The C++ class's settable properties (Get<name>), compared for their defaults.
PROPERTY_NAMES = ("StartVertex", "EndVertex", "StartPoint", "EndPoint", "UseCoordinates",
                  "ClosedLoop", "Global", "MaximumIterations", "ConvergenceTolerance", "OutputInitialPath",
                  "SplitLegs", "NumberOfThreads", "MergeCoincidentPoints", "MergeTolerance", "ShowLengthAnnotation", "TopologyBuildCount", "EndpointSource")


def defaults(filter_class):
    geodesic = filter_class()
    # A property one of the filters lacks shows as missing in the comparison.
    values = {name: getattr(geodesic, "Get" + name)() for name in PROPERTY_NAMES
              if hasattr(geodesic, "Get" + name)}
    values["InputPorts"] = geodesic.GetNumberOfInputPorts()
    values["OutputPorts"] = geodesic.GetNumberOfOutputPorts()
    return {k: list(v) if isinstance(v, tuple) else v for k, v in values.items()}


def _two_pieces():
    """A small triangle (the first points) and a larger bumpy grid apart from it."""
    nx, ny = 5, 4
    grid = [tuple(p + (0, 0, 3)) for p in _grid_points(nx, ny)]
    cells = [[0, 1, 2]] + [[3 + c for c in t] for j in range(ny - 1) for i in range(nx - 1) for t in (
        (j * nx + i, j * nx + i + 1, (j + 1) * nx + i), (j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i))]
    return _polydata([(0, 0, 0), (0.1, 0, 0), (0, 0.1, 0)] + grid, polys=cells)


# Inputs on which no endpoint is set: the far-apart default endpoints.
DEFAULT_INPUTS = {"sphere": lambda: baseline_cases.read_polydata(os.path.join(DATA_DIR, "sphere.vtp")),
                  "two_pieces": _two_pieces, "cube_soup": cube_soup, "tet_block": tet_block,
                  "no_input": None}


def run_default_endpoints(filter_class, name):
    """(output, what the filter says of its default endpoints) on DEFAULT_INPUTS[name]."""
    geodesic = filter_class()
    messages = Messages(geodesic)
    if DEFAULT_INPUTS[name] is not None:
        geodesic.SetInputData(DEFAULT_INPUTS[name]())
    ranges = [list(geodesic.GetDefaultStartPointRange()), list(geodesic.GetDefaultEndPointRange())]
    builds = geodesic.GetTopologyBuildCount()
    if DEFAULT_INPUTS[name] is not None:
        geodesic.Update()
    return geodesic.GetOutput(), {"ranges": ranges, "builds_before_update": builds,
                                  "builds": geodesic.GetTopologyBuildCount(),
                                  "source": geodesic.GetEndpointSource(),
                                  "errors": messages.errors, "warnings": messages.warnings}
