"""surfacegeodesics.geodesic_path / geodesic_distance against PyVista's own
edge-only geodesic() / geodesic_distance(): the same call shape, the same
ends and order, IndexError for bad ids, and the C++ filter's lengths."""
import numpy as np
import pytest
import pyvista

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
    with pytest.raises(ValueError, match="^Cannot compute a path through StartVertex/EndVertex: points 0 and 1 "
                                         "are the same surface point"):
        surfacegeodesics.geodesic_path(mesh, 3, 3)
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
