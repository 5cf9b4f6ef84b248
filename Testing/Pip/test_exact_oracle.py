"""The global mode against an independent exact method: pygeodesic's MMP
(Kirsanov's implementation of Surazhsky et al.), vertex to vertex, on random
small meshes: bumpy height fields with random diagonals and holes, and bumpy
closed spheres. Runs where pygeodesic is installed (run-pip-tests.sh puts it
in the newest Python 3.11 environment); pygeodesic crashes on non-manifold
input, so these meshes are manifold."""
import numpy as np
import pytest

geodesic_oracle = pytest.importorskip("pygeodesic.geodesic")

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402

from surfacegeodesics import GeodesicMesh  # noqa: E402


def height_field(n, seed, holes):
    """n x n cells on [0, 1]^2, z random in [0, 0.15], random diagonals,
    `holes` interior cells removed."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1))
    points = np.column_stack([x.ravel(), y.ravel(), 0.15 * rng.random((n + 1) ** 2)])
    removed = set(rng.choice([j * n + i for j in range(2, n - 2) for i in range(2, n - 2)],
                             size=holes, replace=False).tolist())
    faces = []
    for j in range(n):
        for i in range(n):
            if j * n + i in removed:
                continue
            v00 = j * (n + 1) + i
            v10, v01, v11 = v00 + 1, v00 + n + 1, v00 + n + 2
            faces += [[v00, v10, v11], [v00, v11, v01]] if rng.random() < 0.5 else \
                [[v00, v10, v01], [v10, v11, v01]]
    return points, np.array(faces, dtype=np.int64)


def bumpy_sphere(resolution, seed):
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(resolution)
    sphere.SetPhiResolution(resolution)
    sphere.Update()
    data = sphere.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
    points *= 1 + 0.08 * np.random.default_rng(seed).random((len(points), 1))
    faces = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    return points, faces


MESHES = {
    "field-1": lambda: height_field(14, 1, 4),
    "field-2": lambda: height_field(18, 2, 8),
    "field-3": lambda: height_field(10, 3, 0),
    "sphere-1": lambda: bumpy_sphere(16, 4),
    "sphere-2": lambda: bumpy_sphere(22, 5),
}


@pytest.mark.parametrize("name", sorted(MESHES))
def test_global_length_is_the_exact_length(name):
    points, faces = MESHES[name]()
    mesh = GeodesicMesh(points, faces)
    oracle = geodesic_oracle.PyGeodesicAlgorithmExact(points, faces)
    used = np.unique(faces)
    rng = np.random.default_rng(len(name))
    compared = 0
    for _ in range(10):
        a, b = (int(v) for v in rng.choice(used, size=2, replace=False))
        exact, _ = oracle.geodesicDistance(a, b)
        path = mesh.path(a, b)
        assert path.globally_shortest, path.not_globally_shortest_reason
        assert path.length == pytest.approx(exact, rel=1e-9), (name, a, b)
        local = mesh.path(a, b, global_=False)
        assert path.length <= local.length * (1 + 1e-12)
        compared += 1
    assert compared == 10
