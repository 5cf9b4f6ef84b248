"""vtkSurfaceGeodesicPath from /usr/bin/python3: source -> filter -> writer.

Lengths are checked against geometry: on a convex mesh inscribed in a sphere
the geodesic between surface points projected from the sphere is at most the
great-circle distance, and close to it for a fine mesh.
"""
import math
import sys
import unittest

import vtk  # noqa: F401  (the issue's `import vtk` use case must work alongside)
from surfacegeodesics import vtkSurfaceGeodesicPath
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellLocator, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkLineSource, vtkPlaneSource

from geodesic_test_utils import (check_path, field, great_circle, on_sphere, sphere_source,
                                 write_and_read)


def closest_surface_point(surface, x):
    locator = vtkCellLocator()
    locator.SetDataSet(surface)
    locator.BuildLocator()
    closest = [0.0, 0.0, 0.0]
    locator.FindClosestPoint(list(x), closest, vtk.reference(0), vtk.reference(0),
                             vtk.reference(0.0))
    return closest


class FilterPipelineTest(unittest.TestCase):
    def test_sphere_source_to_writer(self):
        sphere = sphere_source(1.0, 64, 32)
        a, b = on_sphere(45, 0), on_sphere(45, 90)
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputConnection(sphere.GetOutputPort())
        geodesic.UseCoordinatesOn()
        geodesic.SetStartPoint(a)
        geodesic.SetEndPoint(b)
        path = write_and_read(geodesic, "python_sphere_latitude45.vtp")
        check_path(self, path, sphere.GetOutput())
        gc = great_circle(a, b)
        self.assertAlmostEqual(gc, math.pi / 3, places=12)
        length = field(path, "GeodesicLength")
        self.assertLessEqual(length, gc + 1e-9)
        self.assertGreater(length, 0.99 * gc)
        self.assertLessEqual(length, field(path, "InitialPathLength") + 1e-12)
        self.assertEqual(field(path, "LocallyShortest"), 1)
        self.assertGreaterEqual(field(path, "Iterations"), 1)

    def test_plane_diagonal_is_straight(self):
        plane = vtkPlaneSource()
        plane.SetOrigin(0, 0, 0)
        plane.SetPoint1(2, 0, 0)
        plane.SetPoint2(0, 1, 0)
        plane.SetResolution(7, 5)
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputConnection(plane.GetOutputPort())
        geodesic.SetStartVertex(0)
        geodesic.SetEndVertex(8 * 6 - 1)
        path = write_and_read(geodesic, "python_plane_diagonal.vtp")
        self.assertAlmostEqual(field(path, "GeodesicLength"), math.sqrt(5), delta=1e-6)
        self.assertGreater(field(path, "InitialPathLength"), math.sqrt(5) + 1e-3)

    def test_numpy_views_without_copies(self):
        sphere = sphere_source(1.0, 32, 16)
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputConnection(sphere.GetOutputPort())
        geodesic.SetStartVertex(0)
        geodesic.SetEndVertex(1)
        geodesic.Update()
        output = geodesic.GetOutput()
        wrapped = dsa.WrapDataObject(output)
        n = output.GetNumberOfPoints()
        self.assertEqual(wrapped.Points.shape, (n, 3))
        self.assertEqual(str(wrapped.Points.dtype), "float64")
        arc = wrapped.PointData["ArcLength"]
        self.assertEqual(arc.shape, (n,))
        self.assertEqual(wrapped.PointData["ParametricCoordinates"].shape, (n, 3))
        self.assertEqual(wrapped.PointData["ElementVertices"].shape, (n, 3))
        self.assertAlmostEqual(float(arc[-1]), float(wrapped.FieldData["GeodesicLength"][0]), 12)
        self.assertTrue((arc[1:] >= arc[:-1]).all())
        # The numpy array is a view of the VTK array: a write shows through.
        vtk_array = output.GetPointData().GetArray("ArcLength")
        view = vtk_to_numpy(vtk_array)
        saved = float(view[1])
        view[1] = -7.0
        self.assertEqual(vtk_array.GetValue(1), -7.0)
        self.assertEqual(float(wrapped.PointData["ArcLength"][1]), -7.0)
        view[1] = saved
        try:
            import pyvista
        except ImportError:
            return
        mesh = pyvista.wrap(output)
        self.assertEqual(mesh.n_points, n)
        self.assertAlmostEqual(float(mesh.field_data["GeodesicLength"][0]),
                               float(arc[-1]), 12)

    def test_picked_points_off_the_surface_are_projected(self):
        sphere = sphere_source(1.0, 48, 24)
        sphere.Update()
        surface = sphere.GetOutput()
        a = tuple(1.5 * x for x in on_sphere(30, 10))  # above the surface
        b = tuple(0.5 * x for x in on_sphere(-20, 100))  # inside the sphere
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputData(surface)
        geodesic.UseCoordinatesOn()
        geodesic.SetStartPoint(a)
        geodesic.SetEndPoint(b)
        path = write_and_read(geodesic, "python_picked_points.vtp")
        check_path(self, path, surface)
        n = path.GetNumberOfPoints()
        # Each end is the closest surface point (vtkCellLocator agrees), in a face.
        for x, i in ((a, 0), (b, n - 1)):
            expected = closest_surface_point(surface, x)
            got = path.GetPoint(i)
            for j in range(3):
                self.assertAlmostEqual(got[j], expected[j], delta=1e-9)
            self.assertNotEqual(path.GetPointData().GetArray("ElementType").GetTuple1(i), 0)
        gc = great_circle(a, b)
        self.assertAlmostEqual(field(path, "GeodesicLength"), gc, delta=0.02 * gc)

    def test_second_input_port_gives_the_waypoints(self):
        sphere = sphere_source(1.0, 48, 24)
        sphere.Update()
        surface = sphere.GetOutput()
        line = vtkLineSource()  # 3 points: two on the sphere, one inside
        line.SetPoint1(on_sphere(10, 0))
        line.SetPoint2(on_sphere(10, 90))
        line.SetResolution(2)
        line.Update()
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputData(surface)
        geodesic.SetWaypointsConnection(line.GetOutputPort())
        geodesic.AddWaypointId(0)  # lower precedence: ignored
        geodesic.AddWaypointId(1)
        geodesic.SplitLegsOn()
        path = write_and_read(geodesic, "python_waypoints_port.vtp")
        self.assertEqual(geodesic.GetEndpointSource(), 1)
        check_path(self, path, surface, cells=2)
        projected = [closest_surface_point(surface, line.GetOutput().GetPoint(i)) for i in range(3)]
        # Legs share the middle waypoint, which is the projected midpoint.
        middle = path.GetCell(0).GetPointIds().GetId(path.GetCell(0).GetNumberOfPoints() - 1)
        self.assertEqual(middle, path.GetCell(1).GetPointIds().GetId(0))
        for j in range(3):
            self.assertAlmostEqual(path.GetPoint(middle)[j], projected[1][j], delta=1e-9)
        legs = great_circle(projected[0], projected[1]) + great_circle(projected[1], projected[2])
        self.assertAlmostEqual(field(path, "GeodesicLength"), legs, delta=0.02 * legs)

        # A vtkPoints list (precedence 2) once the port is disconnected.
        geodesic.SetWaypointsConnection(None)
        points = vtkPoints()
        points.InsertNextPoint(on_sphere(0, 0))
        points.InsertNextPoint(on_sphere(0, 120))
        geodesic.SetWaypoints(points)
        geodesic.SplitLegsOff()
        geodesic.Update()
        self.assertEqual(geodesic.GetEndpointSource(), 2)
        gc = great_circle(on_sphere(0, 0), on_sphere(0, 120))
        length = field(geodesic.GetOutput(), "GeodesicLength")
        self.assertLessEqual(length, gc + 1e-9)
        self.assertGreater(length, 0.99 * gc)

    def test_topology_is_reused_while_endpoints_move(self):
        sphere = sphere_source(1.0, 32, 16)
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputConnection(sphere.GetOutputPort())
        geodesic.UseCoordinatesOn()
        lengths = []
        for longitude in (30, 60, 90, 120):
            geodesic.SetStartPoint(on_sphere(0, 0))
            geodesic.SetEndPoint(on_sphere(0, longitude))
            geodesic.Update()
            lengths.append(field(geodesic.GetOutput(), "GeodesicLength"))
        self.assertEqual(geodesic.GetTopologyBuildCount(), 1)
        self.assertEqual(lengths, sorted(lengths))
        sphere.SetPhiResolution(17)
        geodesic.Update()
        self.assertEqual(geodesic.GetTopologyBuildCount(), 2)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
