"""The numpy API (GeodesicMesh): the same paths as the C++ filter, vertex ids,
points, waypoints, loops and options, and ValueError with the filter's
sentences."""
import math
import warnings

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy

from surfacegeodesics import GeodesicMesh, GeodesicPath

import pip_cases
from conftest import assert_same_output

CASES = {case["name"]: case for case in pip_cases.comparison_cases()}


def mesh_of(case_name):
    """GeodesicMesh of a triangle-only case mesh, and that mesh."""
    data = pip_cases.surface(CASES[case_name])
    points = vtk_to_numpy(data.GetPoints().GetData())
    faces = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return GeodesicMesh(points, faces), data


def as_filter_arrays(path):
    """A GeodesicPath in the filter's array names (faces: cell id = row)."""
    return {"points": path.points, "cell_sizes": np.array([len(path)]),
            "GeodesicLength": [path.length], "InitialPathLength": [path.initial_length],
            "Iterations": [path.iterations], "LocallyShortest": [int(path.locally_shortest)],
            "GloballyShortest": [int(path.globally_shortest)],
            "ArcLength": path.arc_length, "ElementType": path.element_type,
            "ElementId": path.element_id, "ElementVertices": path.element_vertices,
            "ParametricCoordinates": path.weights, "vtkOriginalPointIds": path.original_point_ids}


@pytest.mark.parametrize("name", ["sphere_vertices", "terrain_picked", "torus_closed_loop",
                                  "sphere_initial_path", "terrain_capped", "plane_with_hole_around",
                                  "terrain_picked_local"])
def test_same_paths_as_the_cxx_filter(name, cxx_reference):
    case = CASES[name]
    mesh, _ = mesh_of(name)
    options = dict(max_iterations=case.get("maximum_iterations", 10000),
                   initial_path=case.get("output_initial_path", False), global_=case.get("global", True))
    if "start_vertex" in case:
        path = mesh.path(case["start_vertex"], case["end_vertex"], **options)
    elif "start_point" in case:
        path = mesh.path(case["start_point"], case["end_point"], **options)
    else:
        path = mesh.path_through(np.array(case["waypoint_ids"]), closed_loop=case.get("closed_loop", False),
                                 **options)
    assert isinstance(path, GeodesicPath)
    assert_same_output(as_filter_arrays(path), cxx_reference.arrays(name), name)


def test_mesh_is_reused_for_many_queries():
    mesh, data = mesh_of("data_sphere_ids")
    assert (mesh.n_points, mesh.n_faces) == (data.GetNumberOfPoints(), data.GetNumberOfPolys())
    lengths = [mesh.distance(0, v) for v in range(1, 200, 20)]
    assert all(0 < d <= math.pi + 1e-9 for d in lengths)
    path = mesh.path_through([0, (0.0, 1.0, 0.0), 500], closed_loop=True)
    assert len(path.leg_starts) == 3 and path.points[0].tolist() == path.points[-1].tolist()
    np.testing.assert_allclose(path.arc_length[-1], path.length, rtol=1e-12)


def test_legs_on_threads_give_the_same_path():
    # The legs run in parallel (threads=, 0 by default: all cores); the path
    # is the same to the last bit on any number of threads.
    mesh, _ = mesh_of("data_sphere_ids")
    paths = [mesh.path_through([0, 300, 700, 1, 1000], closed_loop=True, threads=n) for n in (1, 2, 0)]
    for path in paths[1:]:
        for name, value in as_filter_arrays(path).items():
            assert np.array_equal(value, as_filter_arrays(paths[0])[name]), name
        assert path.leg_starts.tolist() == paths[0].leg_starts.tolist()


def test_flat_cell_array_faces():
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.2]], float)
    flat = np.array([3, 0, 1, 2, 3, 1, 3, 2])
    path = GeodesicMesh(points, flat).path(0, 3)
    two_d = GeodesicMesh(points, flat.reshape(-1, 4)[:, 1:]).path(0, 3)
    assert path.length == two_d.length and path.length > 0
    # A quad is triangulated as the filters do (here along 1-2, the fan of
    # its first ear): the same path, its edge points named by cell 0.
    quad = GeodesicMesh(points, [4, 0, 1, 3, 2]).path(0, 3)
    assert quad.points.tolist() == path.points.tolist()
    assert quad.element_id.tolist() == [0, 0, 3]
    with pytest.raises(ValueError, match=r"must be \[n, n ids, n, n ids, ...\] with n >= 3; the cell at "
                                         r"index 5 is not"):
        GeodesicMesh(points, [4, 0, 1, 3, 2, 2, 0, 1])


SQUARE = (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [5, 5, 5]], float),
          np.array([[0, 1, 2], [1, 3, 2]]))


@pytest.mark.parametrize("call, message", [
    (lambda m: m.path(0, 7), "EndVertex = 7 is not a point id of the input (valid ids: 0 to 4): "
                             "set a valid id or give coordinates instead."),
    (lambda m: m.path(-1, 3), "StartVertex = -1 is not a point id of the input (valid ids: 0 to 4): "
                              "set a valid id (-1 means unset) or give coordinates instead."),
    (lambda m: m.path(0, 4), "EndVertex = 4 is a point that no polygon uses: pick a point of the surface."),
    (lambda m: m.path((0, math.nan, 0), 3), "StartPoint = (0, nan, 0) is not a finite coordinate: "
                                            "give a real point."),
    (lambda m: m.path_through([2]), "WaypointIds gives 1 waypoint; a path needs at least two."),
    (lambda m: m.path_through([1, 1], closed_loop=True),
     "Cannot compute a path through WaypointIds: a closed loop needs at least two distinct points; "
     "all 2 waypoints are the same surface point"),
    (lambda m: m.path_through([0, (1, 1, 0), "x"]), "Waypoints point 2 = 'x' is neither a vertex id "
                                                    "nor a point"),
])
def test_bad_queries_raise_value_error(call, message):
    with pytest.raises(ValueError) as error:
        call(GeodesicMesh(*SQUARE))
    assert str(error.value).startswith(message)


def test_bad_meshes_raise_value_error():
    with pytest.raises(ValueError, match=r"^points must be an \(N, 3\) array"):
        GeodesicMesh(np.zeros((4, 2)), [[0, 1, 2]])
    with pytest.raises(ValueError, match="^The input surface is not a valid triangle mesh: "):
        GeodesicMesh(SQUARE[0], [[0, 1, 9]])
    with pytest.raises(ValueError, match=r"^The input has no polygons or triangle strips \(5 points"):
        GeodesicMesh(SQUARE[0], np.zeros((0, 3), int))
    with pytest.raises(ValueError, match="integer vertex ids"):
        GeodesicMesh(SQUARE[0], [[0.0, 1.0, 2.0]])


def test_warnings_and_progress():
    points = np.vstack([SQUARE[0], [[0, 0, 0]]])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        mesh = GeodesicMesh(points, [[0, 1, 2], [1, 3, 2], [0, 1, 5]])
    assert any("degenerate triangles" in str(w.message) for w in caught)
    seen = []
    mesh.path(0, 3, progress=lambda f: seen.append(f) or True)
    assert seen and all(0 <= f <= 1 for f in seen)
    for stop in (False, 0, np.bool_(False)):
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a cancelled query warns of nothing
            with pytest.raises(ValueError, match="^The path for StartVertex/EndVertex was cancelled by the "
                                                 "progress callback: no path was computed"):
                mesh.path(0, 3, progress=lambda f, stop=stop: stop)
    # A callback that returns nothing (a print) or a true value goes on.
    for go_on in (lambda f: None, lambda f: 1, lambda f: np.bool_(True)):
        assert mesh.path(0, 3, progress=go_on).length == mesh.path(0, 3).length


def test_global_and_local_modes():
    mesh, _ = mesh_of("data_terrain_corners")
    case = CASES["data_terrain_corners"]
    certified = mesh.path(case["start_point"], case["end_point"])  # global_=True by default
    local = mesh.path(case["start_point"], case["end_point"], global_=False)
    assert certified.globally_shortest and certified.locally_shortest
    assert not local.globally_shortest and local.not_globally_shortest_reason
    assert certified.length <= local.length * (1 + 1e-12)
    initial = mesh.path(case["start_point"], case["end_point"], initial_path=True)
    assert not initial.globally_shortest and initial.length >= local.length


def test_one_mesh_from_several_threads():
    """Queries on one GeodesicMesh from several Python threads run one at a
    time (its solver's scratch is not shared), each with the path it asked for."""
    import threading
    mesh, _ = mesh_of("data_terrain_corners")
    pairs = [(0, mesh.n_points - 1 - k) for k in range(0, 40, 5)]
    expected = [mesh.path(a, b, global_=False).length for a, b in pairs]
    got, failures = {}, []

    def worker(index):
        try:
            for _ in range(5):
                a, b = pairs[index]
                got.setdefault(index, set()).add(mesh.path(a, b, global_=False, progress=lambda f: True).length)
        except Exception as error:  # reported below
            failures.append(error)
    threads = [threading.Thread(target=worker, args=(i,)) for i in range(len(pairs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []
    assert [got[i] for i in range(len(pairs))] == [{length} for length in expected]


def test_start_equals_end_and_repeated_waypoints():
    mesh = GeodesicMesh(*SQUARE)
    for start, end in ((1, 1), (1, (1.0, 0.0, 0.0)), ((0.5, 0.5, 0.0), (0.5, 0.5, 0.0))):
        path = mesh.path(start, end)
        assert len(path) == 1 and path.length == 0.0 and mesh.distance(start, end) == 0.0
        assert path.locally_shortest and path.globally_shortest
        assert list(path.leg_starts) == [0] and list(path.arc_length) == [0.0]
    assert list(mesh.path(1, 1).original_point_ids) == [1]
    assert list(mesh.path((0.5, 0.5, 0.0), (0.5, 0.5, 0.0)).original_point_ids) == [-1]
    # A waypoint equal to the one before it is skipped: the path of the others.
    once = mesh.path_through([0, 3, 2])
    for repeated in ([0, 0, 3, 2, 2], [0, (0.0, 0.0, 0.0), 3, 3, (0.0, 1.0, 0.0)]):
        path = mesh.path_through(repeated)
        np.testing.assert_array_equal(path.points, once.points)
        assert list(path.leg_starts) == list(once.leg_starts) and path.length == once.length


@pytest.mark.parametrize("make_id", [np.int8, np.uint8, np.int16, np.uint32, np.int64, np.uint64,
                                     np.array, lambda v: np.array(v, dtype=np.int16)],
                         ids=["int8", "uint8", "int16", "uint32", "int64", "uint64", "0-d", "0-d int16"])
def test_numpy_integers_are_vertex_ids(make_id):
    mesh = GeodesicMesh(*SQUARE)
    expected = mesh.path(0, 3)
    path = mesh.path(make_id(0), make_id(3))
    np.testing.assert_array_equal(path.points, expected.points)
    assert list(path.original_point_ids[[0, -1]]) == [0, 3]
    assert mesh.distance(make_id(0), 3) == expected.length
    np.testing.assert_array_equal(mesh.path_through([make_id(0), make_id(3)]).points, expected.points)
    np.testing.assert_array_equal(mesh.path_through([make_id(0), (1.0, 1.0, 0.0)]).points, expected.points)
    with pytest.raises(ValueError, match="^EndVertex = 7 is not a point id of the input"):
        mesh.path(make_id(0), make_id(7))
    # Not ids: bools, and arrays that are not 0-d integers.
    for not_an_id in (np.bool_(True), np.array(True), np.array([3]), np.array(3.0)):
        with pytest.raises(ValueError, match="is neither a vertex id nor a point"):
            mesh.path(0, not_an_id)


def test_original_point_ids():
    mesh, _ = mesh_of("sphere_vertices")
    path = mesh.path(100, 700)
    vertex = path.element_type == 0
    np.testing.assert_array_equal(path.original_point_ids[vertex], path.element_id[vertex])
    np.testing.assert_array_equal(path.original_point_ids[~vertex], -1)
    assert not vertex.all() and path.original_point_ids[0] == 100


@pytest.mark.parametrize("name", [case["name"] for case in pip_cases.mirror_cases()])
def test_polygons_give_the_cxx_filters_path(name, cxx_reference):
    # The mirror-symmetric polygon mesh as PyVista's faces (a flat cell
    # array of quads, pentagons and hexagons): triangulated by the core as
    # both filters do, the numpy API gives the C++ filter's path point for
    # point, its edge and face points named by their polygon (test_vtk_filter
    # compares the pip filter the same way, with each pip VTK).
    case = CASES[name]
    points, polygons = pip_cases.mirror_polygons_cells()
    mesh = GeodesicMesh(points, np.concatenate([[len(cell)] + cell for cell in polygons]))
    assert mesh.warnings == []
    options = dict(global_=case.get("global", True))
    if "start_vertex" in case:
        path = mesh.path(case["start_vertex"], case["end_vertex"], **options)
    elif "start_point" in case:
        path = mesh.path(case["start_point"], case["end_point"], **options)
    else:
        path = mesh.path_through(case["waypoint_ids"], closed_loop=case["closed_loop"], **options)
    expected = cxx_reference.arrays(name)
    assert_same_output(as_filter_arrays(path), expected, name)
    if name == "mirror_polygons_axis":
        # The path goes round the bump by one side: its mirror image, as long,
        # is another path, which a front end with other triangles could give.
        mirrored = path.points * [-1, 1, 1]
        assert np.max(np.abs(mirrored - expected["points"])) > 0.5
        assert abs(np.mean(path.points[:, 0])) > 0.2
