"""PyVista's own tests of PolyData.geodesic() / geodesic_distance()
(pyvista/pyvista, tests/core/test_polydata.py: test_geodesic,
test_geodesic_fail, test_geodesic_distance), ported to
surfacegeodesics.geodesic_path / geodesic_distance with PyVista's fixtures.
Each check is kept where our helpers follow PyVista; where exactness
legitimately differs (PyVista's path runs along edges, so every point is a
vertex and lengths are edge-only), the check is replaced by the exact one
and a comment says why (docs/pyvista.md)."""
import numpy as np
import pytest
import pyvista as pv

from surfacegeodesics import geodesic_distance, geodesic_path

radius = 0.5


@pytest.fixture
def sphere():
    # PyVista's test_polydata.py fixture (it shadows the conftest's sphere).
    return pv.Sphere(radius=radius, theta_resolution=10, phi_resolution=10)


@pytest.fixture
def plane():
    # PyVista's conftest fixture: a quad grid, 11 x 11 points.
    return pv.Plane(direction=(0, 0, -1))


def test_geodesic(sphere):
    start, end = 0, sphere.n_points - 1
    geodesic = geodesic_path(sphere, start, end)
    assert isinstance(geodesic, pv.PolyData)
    assert "vtkOriginalPointIds" in geodesic.array_names
    ids = geodesic.point_data["vtkOriginalPointIds"]
    # PyVista: np.allclose(geodesic.points, sphere.points[ids]), every point
    # being a vertex of its edge path. Ours crosses faces, where the id is
    # -1 (exactness differs); where it is a vertex, it is exactly that vertex.
    on_vertex = ids >= 0
    assert on_vertex[0] and on_vertex[-1]
    assert not on_vertex.all()
    np.testing.assert_array_equal(ids[~on_vertex], -1)
    np.testing.assert_array_equal(geodesic.points[on_vertex], sphere.points[ids[on_vertex]])

    # check keep_order
    geodesic_legacy = geodesic_path(sphere, start, end, keep_order=False)
    assert geodesic_legacy["vtkOriginalPointIds"][0] == end
    geodesic_ordered = geodesic_path(sphere, start, end, keep_order=True)
    assert geodesic_ordered["vtkOriginalPointIds"][0] == start

    # finally, inplace
    geodesic_inplace = geodesic_path(sphere, start, end, inplace=True)
    assert geodesic_inplace is sphere
    np.testing.assert_array_equal(geodesic.points, sphere.points)


def test_geodesic_fail(sphere, plane):
    with pytest.raises(IndexError):
        geodesic_path(sphere, -1, -1)
    with pytest.raises(IndexError):
        geodesic_path(sphere, sphere.n_points, 0)

    # PyVista raises NotAllTrianglesError on the quads of a plane; the filter
    # ear-cuts polygons itself, so the path exists: along the plane's edge
    # from corner 0 to corner 10, exactly its side of length 1.
    path = geodesic_path(plane, 0, 10)
    assert path.field_data["GeodesicLength"][0] == pytest.approx(1.0, rel=1e-15)
    assert path.field_data["GloballyShortest"][0] == 1


def test_geodesic_distance(sphere):
    distance = geodesic_distance(sphere, 0, sphere.n_points - 1)
    assert isinstance(distance, float)
    # Exactness differs from PyVista's edge-only length: ours is shorter, and
    # at least the straight chord between the ends (the sphere's points lie
    # on it, so the great-circle arc bounds the polyhedron's geodesic above).
    a, b = sphere.points[0].astype(float), sphere.points[-1].astype(float)
    chord = np.linalg.norm(a - b)
    arc = 2 * radius * np.arcsin(chord / (2 * radius))
    assert chord < distance <= arc + 1e-12
    assert distance < sphere.geodesic_distance(0, sphere.n_points - 1)

    # Use scalar weights: PyVista weights the edges by point scalars; the
    # geodesic of the surface has no such weights, so only False is accepted.
    assert geodesic_distance(sphere, 0, sphere.n_points - 1, use_scalar_weights=False) == distance
    with pytest.raises(ValueError, match="^use_scalar_weights=True is not supported"):
        geodesic_distance(sphere, 0, sphere.n_points - 1, use_scalar_weights=True)


def test_geodesic_distance_docstring_example():
    # PyVista's docstring: pv.Sphere().geodesic_distance(0, 100) is 'Length
    # is 0.812' along edges; the geodesic across faces is shorter.
    sphere = pv.Sphere()
    assert f"Length is {sphere.geodesic_distance(0, 100):.3f}" == "Length is 0.812"
    length = geodesic_distance(sphere, 0, 100)
    assert length < sphere.geodesic_distance(0, 100)
    a, b = sphere.points[0].astype(float), sphere.points[100].astype(float)
    assert np.linalg.norm(a - b) < length
