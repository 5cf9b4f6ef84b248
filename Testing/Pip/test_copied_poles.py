"""The PyVista helpers and the numpy API on a UV sphere as other tools make
it (issue 27): a copy of each pole per meridian, the copies differing in
their last bits, and a seam column. Every pair PyVista's own edge-only
geodesic() connects gets a path no longer than it, certified, and no error;
the two front ends agree."""
import math
import sys

import numpy as np
import pytest
import pyvista

import surfacegeodesics


def uv_sphere_with_copied_poles(n_lon=24, n_lat=12, ulps=8, seed=3):
    rng = np.random.default_rng(seed)
    theta = np.pi * np.arange(n_lat + 1) / n_lat
    phi = 2 * np.pi * np.arange(n_lon + 1) / n_lon  # the seam column: sin(2 pi) is not 0
    t, p = np.meshgrid(theta, phi, indexing="ij")
    points = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
    points[[0, -1]] += rng.uniform(-ulps, ulps, points[[0, -1]].shape) * sys.float_info.epsilon
    points = points.reshape(-1, 3)
    columns = n_lon + 1
    faces = []
    for i in range(n_lat):
        for j in range(n_lon):
            a, b, c, d = i * columns + j, (i + 1) * columns + j, (i + 1) * columns + j + 1, i * columns + j + 1
            faces += [(a, b, c), (a, c, d)]
    return points, np.array(faces)


def edge_length(mesh, start, end):
    """PyVista's edge path, measured on the mesh's own (double) points: its
    output's points are single precision."""
    ids = mesh.geodesic(start, end)["vtkOriginalPointIds"]
    return float(np.linalg.norm(np.diff(mesh.points[ids], axis=0), axis=1).sum())


def test_no_path_longer_than_pyvistas_edge_path():
    points, faces = uv_sphere_with_copied_poles()
    mesh = pyvista.PolyData(points, np.hstack([np.full((len(faces), 1), 3), faces]).ravel())
    numpy_mesh = surfacegeodesics.GeodesicMesh(points, faces, warn=False)
    rng = np.random.default_rng(11)
    checked = 0
    for start, end in rng.integers(0, len(points), size=(40, 2)):
        if np.linalg.norm(points[start] - points[end]) < 1e-9:
            continue  # copies of one point
        edges = edge_length(mesh, start, end)
        path = surfacegeodesics.geodesic_path(mesh, int(start), int(end))
        length = path.field_data["GeodesicLength"][0]
        assert length <= edges * (1 + 1e-9), (start, end)
        assert path.field_data["GloballyShortest"][0] == 1, (start, end)
        ours = numpy_mesh.path(int(start), int(end))
        assert ours.globally_shortest
        assert abs(ours.length - length) <= 1e-12 * length
        checked += 1
    assert checked > 30


def test_merge_tolerance_zero_keeps_the_poles_apart():
    points, faces = uv_sphere_with_copied_poles()
    columns = 25
    with pytest.warns(RuntimeWarning):
        path = surfacegeodesics.GeodesicMesh(points, faces, merge_tolerance=0).path(columns + 3, columns + 15)
    assert not path.globally_shortest
    assert "could not be kept" in path.not_globally_shortest_reason
    welded = surfacegeodesics.GeodesicMesh(points, faces).path(columns + 3, columns + 15)
    assert welded.globally_shortest
    assert welded.length < path.length
