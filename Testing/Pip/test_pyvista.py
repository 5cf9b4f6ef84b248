"""surfacegeodesics.geodesic_path / geodesic_distance against PyVista's own
edge-only geodesic() / geodesic_distance(): the same call shape, the same
ends and order (keep_order), vtkOriginalPointIds, IndexError for bad ids,
start == end, numpy ids, and the C++ filter's lengths. PyVista's own tests,
ported, are in test_pyvista_ported.py."""
import numpy as np
import pytest
import pyvista
from vtkmodules.vtkCommonCore import VTK_ID_TYPE

import surfacegeodesics

import pip_cases

CASES = {case["name"]: case for case in pip_cases.comparison_cases()}


def read(name):
    return pyvista.wrap(pip_cases.surface(CASES[name]))


def test_same_call_as_pyvista_and_shorter(cxx_reference):
    mesh = read("sphere_vertices")
    ours = surfacegeodesics.geodesic_path(mesh, 100, 700)
    theirs = mesh.geodesic(100, 700)
    assert isinstance(ours, pyvista.PolyData)
    # vtkDijkstraGraphGeodesicPath writes float points, ours are double.
    np.testing.assert_allclose(ours.points[[0, -1]], theirs.points[[0, -1]], rtol=0, atol=1e-7)
    np.testing.assert_array_equal(ours.points[0], mesh.points[100])
    np.testing.assert_array_equal(ours.points[-1], mesh.points[700])
    expected = cxx_reference.arrays("sphere_vertices")
    assert ours.n_points == len(expected["points"])
    assert abs(ours.field_data["GeodesicLength"][0] - expected["GeodesicLength"][0]) <= 1e-12
    for name in pip_cases.POINT_ARRAYS:
        assert name in ours.point_data
    for name in pip_cases.FIELD_ARRAYS:
        assert name in ours.field_data
    distance = surfacegeodesics.geodesic_distance(mesh, 100, 700)
    assert distance == ours.field_data["GeodesicLength"][0]
    assert distance < mesh.geodesic_distance(100, 700)


def test_order_from_start_to_end():
    mesh = read("terrain_picked")
    forward = surfacegeodesics.geodesic_path(mesh, 8085, 3630)
    backward = surfacegeodesics.geodesic_path(mesh, 3630, 8085, keep_order=True)
    np.testing.assert_array_equal(forward.points[0], mesh.points[8085])
    np.testing.assert_array_equal(backward.points[0], mesh.points[3630])
    assert abs(forward.field_data["GeodesicLength"][0] - backward.field_data["GeodesicLength"][0]) < 1e-9


def test_points_and_options(cxx_reference):
    case = CASES["terrain_picked"]
    mesh = read("terrain_picked")
    path = surfacegeodesics.geodesic_path(mesh, case["start_point"], case["end_point"], progress_bar=True)
    expected = cxx_reference.arrays("terrain_picked")
    assert path.n_points == len(expected["points"])
    np.testing.assert_allclose(path["ArcLength"], expected["ArcLength"], rtol=0, atol=1e-12)
    initial = surfacegeodesics.geodesic_distance(mesh, 8085, 3630, initial_path=True)
    assert initial > surfacegeodesics.geodesic_distance(mesh, 8085, 3630)
    mixed = surfacegeodesics.geodesic_path(mesh, 8085, mesh.points[3630])
    assert mixed.n_points > 2


def test_errors_like_pyvista():
    mesh = read("sphere_vertices")
    for bad in ((0, mesh.n_points), (-1, 5)):
        with pytest.raises(IndexError, match="Invalid point indices."):
            mesh.geodesic(*bad)
        with pytest.raises(IndexError, match="Invalid point indices."):
            surfacegeodesics.geodesic_path(mesh, *bad)
        with pytest.raises(IndexError):
            surfacegeodesics.geodesic_distance(mesh, *bad)
    with pytest.raises(TypeError, match="pyvista.PolyData"):
        surfacegeodesics.geodesic_path(pyvista.ImageData(dimensions=(3, 3, 3)), 0, 1)


def test_endpoints_neither_ids_nor_points():
    mesh = read("sphere_vertices")
    for bad in (1.5, True, None, "0", (1.0, 2.0), np.zeros((2, 3))):
        with pytest.raises(TypeError, match="is neither a point id \\(an integer\\) nor a point \\(x, y, z\\)"):
            surfacegeodesics.geodesic_path(mesh, bad, 5)
    # A point as a (1, 3) array, as numpy slices give it.
    one_row = surfacegeodesics.geodesic_path(mesh, mesh.points[100:101], 700)
    assert one_row.field_data["GeodesicLength"][0] == pytest.approx(
        surfacegeodesics.geodesic_distance(mesh, 100, 700), rel=1e-12)


def test_filter_warnings_reach_python():
    """The filter's warnings (here: a degenerate triangle ignored) are Python
    warnings, not lost in PyVista's output window."""
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [2, 0, 0]], dtype=float)
    faces = np.hstack([[3, 0, 1, 2], [3, 1, 3, 2], [3, 0, 1, 4]])
    mesh = pyvista.PolyData(points, faces)
    with pytest.warns(RuntimeWarning, match="degenerate"):
        path = surfacegeodesics.geodesic_path(mesh, 0, 3)
    assert path.field_data["GeodesicLength"][0] == pytest.approx(np.sqrt(2), rel=1e-12)


def test_inplace():
    mesh = read("sphere_vertices")
    result = surfacegeodesics.geodesic_path(mesh, 100, 700, inplace=True)
    assert result is mesh
    assert "GeodesicLength" in mesh.field_data and mesh.n_cells == 1


def test_keep_order_false_runs_from_end_to_start_as_pyvista():
    mesh = read("terrain_picked")
    forward = surfacegeodesics.geodesic_path(mesh, 8085, 3630)
    backward = surfacegeodesics.geodesic_path(mesh, 8085, 3630, keep_order=False)
    theirs = mesh.geodesic(8085, 3630, keep_order=False)
    assert theirs["vtkOriginalPointIds"][0] == 3630
    assert backward["vtkOriginalPointIds"][0] == 3630 and backward["vtkOriginalPointIds"][-1] == 8085
    np.testing.assert_array_equal(backward.points, forward.points[::-1])
    for name in forward.point_data.keys():
        if name != "ArcLength":
            np.testing.assert_array_equal(backward[name], forward[name][::-1], err_msg=name)
            assert backward.point_data[name].dtype == forward.point_data[name].dtype
    length = forward.field_data["GeodesicLength"][0]
    assert backward.field_data["GeodesicLength"][0] == length
    # ArcLength from the new first point: 0 there, the length at the end.
    arc = backward["ArcLength"]
    assert arc[0] == 0.0 and arc[-1] == length
    np.testing.assert_allclose(arc, length - forward["ArcLength"][::-1], rtol=0, atol=0)
    np.testing.assert_allclose(np.diff(arc), np.linalg.norm(np.diff(backward.points, axis=0), axis=1),
                               rtol=0, atol=1e-12)
    assert backward.active_scalars_name == "ArcLength"
    np.testing.assert_array_equal(backward.lines, forward.lines)


def test_original_point_ids_name_the_vertices():
    mesh = read("sphere_vertices")
    path = surfacegeodesics.geodesic_path(mesh, 100, 700)
    ids = path.point_data["vtkOriginalPointIds"]
    # 64-bit ids as PyVista's (its id list through numpy: a vtkLongArray of
    # int64 here; ours a vtkIdTypeArray, as the C++ filter's).
    theirs = mesh.geodesic(100, 700)
    assert path.GetPointData().GetArray("vtkOriginalPointIds").GetDataType() == VTK_ID_TYPE
    assert ids.dtype == theirs["vtkOriginalPointIds"].dtype == np.int64
    vertex = path["ElementType"] == 0
    np.testing.assert_array_equal(ids[vertex], path["ElementId"][vertex])
    np.testing.assert_array_equal(ids[~vertex], -1)
    np.testing.assert_array_equal(path.points[vertex], mesh.points[ids[vertex]])
    assert ids[0] == 100 and ids[-1] == 700 and not vertex.all()


def test_use_scalar_weights():
    mesh = read("sphere_vertices")
    mesh["weights"] = np.arange(mesh.n_points, dtype=float)
    unweighted = surfacegeodesics.geodesic_path(mesh, 100, 700, use_scalar_weights=False)
    assert unweighted.field_data["GeodesicLength"][0] == surfacegeodesics.geodesic_distance(mesh, 100, 700)
    for call in (surfacegeodesics.geodesic_path, surfacegeodesics.geodesic_distance):
        with pytest.raises(ValueError, match="^use_scalar_weights=True is not supported: surfacegeodesics "
                                             "computes the geodesic of the surface's own metric"):
            call(mesh, 100, 700, use_scalar_weights=True)


def test_start_equals_end_is_one_point():
    mesh = read("sphere_vertices")
    theirs = mesh.geodesic(5, 5)
    for keep_order in (True, False):
        path = surfacegeodesics.geodesic_path(mesh, 5, 5, keep_order=keep_order)
        assert path.n_points == theirs.n_points == 1
        assert path.n_cells == theirs.n_cells == 1
        np.testing.assert_array_equal(path.points[0], mesh.points[5])
        assert path["vtkOriginalPointIds"][0] == theirs["vtkOriginalPointIds"][0] == 5
        assert path["ArcLength"][0] == 0.0
        for name, value in (("GeodesicLength", 0.0), ("LocallyShortest", 1), ("GloballyShortest", 1)):
            assert path.field_data[name][0] == value, name
    distance = surfacegeodesics.geodesic_distance(mesh, 5, 5)
    assert distance == 0.0 and isinstance(distance, float)
    assert surfacegeodesics.geodesic_distance(mesh, mesh.points[5], 5) == 0.0


def test_all_pairs_of_a_point_set():
    """The loop that met start == end on its diagonal: a distance matrix,
    zero on the diagonal, symmetric, with the triangle inequality."""
    mesh = read("sphere_vertices")
    ids = [0, 57, 300, 701]
    d = np.array([[surfacegeodesics.geodesic_distance(mesh, a, b) for b in ids] for a in ids])
    np.testing.assert_array_equal(np.diag(d), 0.0)
    np.testing.assert_allclose(d, d.T, rtol=1e-12, atol=0)
    assert (d[~np.eye(len(ids), dtype=bool)] > 0).all()
    for k in range(len(ids)):
        assert (d <= d[:, [k]] + d[[k], :] + 1e-12).all()


@pytest.mark.parametrize("make_id", [np.int8, np.uint16, np.int32, np.int64, np.uint64, np.intp,
                                     np.array, lambda v: np.array(v, dtype=np.uint8)],
                         ids=["int8", "uint16", "int32", "int64", "uint64", "intp", "0-d", "0-d uint8"])
def test_numpy_integers_are_ids(make_id):
    mesh = read("sphere_vertices")
    expected = surfacegeodesics.geodesic_distance(mesh, 100, 120)
    start = make_id(100)
    path = surfacegeodesics.geodesic_path(mesh, start, make_id(120))
    assert list(path["vtkOriginalPointIds"][[0, -1]]) == [100, 120]
    assert path.field_data["GeodesicLength"][0] == expected > 0
    assert surfacegeodesics.geodesic_distance(mesh, start, 120) == expected
    if mesh.n_points <= np.iinfo(np.asarray(start).dtype).max:
        with pytest.raises(IndexError, match="Invalid point indices."):
            surfacegeodesics.geodesic_path(mesh, make_id(100), make_id(mesh.n_points))
