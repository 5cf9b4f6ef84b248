"""A UV sphere as other tools make it (issue 27): each pole is one copy of the
pole point per meridian, the copies differing in their last bits, and the
seam column repeats the first. Merge Coincident Points used to weld only
exactly equal points, so the pole triangles were dropped as degenerate and
the surface cut open there: 21 of 40 pairs came out longer than VTK's
edge-only vtkDijkstraGraphGeodesicPath (the path PyVista's geodesic()
returns), up to 4.7 times, every one certified globally shortest. Now every
pair that the edge path connects gets a path no longer than it, certified,
with no error."""
import math
import random
import sys
import unittest

from surfacegeodesics import vtkSurfaceGeodesicPath
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersModeling import vtkDijkstraGraphGeodesicPath

from geodesic_test_utils import Messages


def uv_sphere_with_copied_poles(n_lon=24, n_lat=12, ulps=8, seed=3):
    rng = random.Random(seed)
    points = vtkPoints()
    points.SetDataTypeToDouble()
    columns = n_lon + 1  # the seam column: phi = 2 pi, where sin is not 0
    for i in range(n_lat + 1):
        theta = math.pi * i / n_lat
        for j in range(columns):
            phi = 2 * math.pi * j / n_lon
            x = [math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)]
            if i in (0, n_lat):
                x = [c + rng.uniform(-ulps, ulps) * sys.float_info.epsilon for c in x]
            points.InsertNextPoint(x)
    polys = vtkCellArray()
    for i in range(n_lat):
        for j in range(n_lon):
            a, b, c, d = (i * columns + j, (i + 1) * columns + j, (i + 1) * columns + j + 1,
                          i * columns + j + 1)
            polys.InsertNextCell(3, (a, b, c))
            polys.InsertNextCell(3, (a, c, d))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    return mesh


def edge_path_length(mesh, start, end):
    """VTK's Dijkstra along edges (PyVista's geodesic), or None unconnected."""
    dijkstra = vtkDijkstraGraphGeodesicPath()
    dijkstra.SetInputData(mesh)
    dijkstra.SetStartVertex(start)
    dijkstra.SetEndVertex(end)
    dijkstra.Update()
    ids = dijkstra.GetIdList()  # its output's points are single precision: the mesh's own
    if ids.GetNumberOfIds() < 2:
        return None
    return sum(math.dist(mesh.GetPoint(ids.GetId(k)), mesh.GetPoint(ids.GetId(k + 1)))
               for k in range(ids.GetNumberOfIds() - 1))


class CopiedPolesTest(unittest.TestCase):
    def test_no_path_longer_than_the_edge_path(self):
        mesh = uv_sphere_with_copied_poles()
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputData(mesh)
        messages = Messages(geodesic)
        rng = random.Random(11)
        checked = 0
        for _ in range(40):
            start, end = rng.randrange(mesh.GetNumberOfPoints()), rng.randrange(mesh.GetNumberOfPoints())
            if math.dist(mesh.GetPoint(start), mesh.GetPoint(end)) < 1e-9:
                continue  # copies of one point
            edges = edge_path_length(mesh, start, end)
            if edges is None:
                continue
            geodesic.SetStartVertex(start)
            geodesic.SetEndVertex(end)
            geodesic.Update()
            self.assertEqual(messages.errors, [], (start, end))
            output = geodesic.GetOutput()
            length = output.GetFieldData().GetArray("GeodesicLength").GetValue(0)
            certified = output.GetFieldData().GetArray("GloballyShortest").GetValue(0)
            self.assertLessEqual(length, edges * (1 + 1e-9), (start, end))
            self.assertEqual(certified, 1, (start, end))
            checked += 1
        self.assertGreater(checked, 30)
        self.assertEqual(geodesic.GetTopologyBuildCount(), 1)

    def test_exact_welding_only_leaves_the_poles_open(self):
        # MergeTolerance 0: the copies stay apart, their triangles have no
        # shape; a path that could cross a pole is not certified.
        mesh = uv_sphere_with_copied_poles()
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputData(mesh)
        geodesic.SetMergeTolerance(0)
        messages = Messages(geodesic)
        geodesic.SetStartVertex(1 * 25 + 3)      # next to the north pole ...
        geodesic.SetEndVertex(1 * 25 + 15)       # ... on the other side of it
        geodesic.Update()
        self.assertEqual(messages.errors, [])
        field = geodesic.GetOutput().GetFieldData()
        self.assertEqual(field.GetArray("GloballyShortest").GetValue(0), 0)
        self.assertTrue(any("could not be kept" in w for w in messages.warnings), messages.warnings)


if __name__ == "__main__":
    unittest.main()
