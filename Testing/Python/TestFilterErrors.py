"""Bad inputs from Python: a clear error text, an empty but valid output that
a writer accepts, and a pipeline that keeps running."""
import math
import sys
import unittest

from surfacegeodesics import vtkSurfaceGeodesicPath
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersModeling import vtkDijkstraGraphGeodesicPath

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from geodesic_test_utils import Messages, check_path, output_path, sphere_source


class FilterErrorsTest(unittest.TestCase):
    def run_filter(self, geodesic, name):
        """Runs the filter into a writer, which must accept the (empty) output;
        the file is not read back (VTK's reader complains about files
        without points)."""
        messages = Messages(geodesic)
        executive = Messages(geodesic.GetExecutive())
        writer = vtkXMLPolyDataWriter()
        writer.SetInputConnection(geodesic.GetOutputPort())
        writer.SetFileName(output_path("python_error_" + name + ".vtp"))
        self.assertEqual(writer.Write(), 1)
        self.assertEqual(executive.errors, [], "RequestData must not fail")
        return geodesic.GetOutput(), messages

    def assert_empty(self, output):
        """Empty as vtkDijkstraGraphGeodesicPath leaves it: points and lines
        that exist and are empty (scripts read GetPoints().GetNumberOfPoints())."""
        self.assertEqual(output.GetNumberOfPoints(), 0)
        self.assertEqual(output.GetNumberOfCells(), 0)
        self.assertIsNotNone(output.GetPoints())
        self.assertEqual(output.GetPoints().GetNumberOfPoints(), 0)
        self.assertIsNotNone(output.GetLines())
        self.assertEqual(output.GetLines().GetNumberOfCells(), 0)

    @staticmethod
    def polydata(points, cells, lines=False):
        """Polydata of the points and of the cells as polygons (or lines)."""
        vtk_points = vtkPoints()
        for p in points:
            vtk_points.InsertNextPoint(*p)
        array = vtkCellArray()
        for cell in cells:
            array.InsertNextCell(len(cell))
            for i in cell:
                array.InsertCellPoint(i)
        data = vtkPolyData()
        data.SetPoints(vtk_points)
        (data.SetLines if lines else data.SetPolys)(array)
        return data

    def assert_one_error(self, data, start, end, name, text):
        """The path from vertex start to end on data: an empty output and one
        error containing text."""
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputData(data)
        geodesic.SetStartVertex(start)
        geodesic.SetEndVertex(end)
        output, messages = self.run_filter(geodesic, name)
        self.assert_empty(output)
        self.assertEqual(len(messages.errors), 1)
        self.assertIn(text, messages.errors[0])

    def test_failure_output_is_empty_like_vtk_dijkstra(self):
        """Two separate spheres, a path from one to the other, after a good
        update: our output and vtkDijkstraGraphGeodesicPath's on the same
        failure are alike (existing, empty points and lines)."""
        two = vtkAppendPolyData()
        for centre in (0, 3):
            source = sphere_source(1.0, 16, 8)
            source.SetCenter(centre, 0, 0)
            source.Update()
            two.AddInputData(source.GetOutput())
        two.Update()
        last = two.GetOutput().GetNumberOfPoints() - 1
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputConnection(two.GetOutputPort())
        geodesic.SetStartVertex(0)
        geodesic.SetEndVertex(1)
        geodesic.Update()
        self.assertGreater(geodesic.GetOutput().GetPoints().GetNumberOfPoints(), 1)
        geodesic.SetEndVertex(last)
        output, messages = self.run_filter(geodesic, "disconnected_after_good")
        self.assert_empty(output)
        self.assertIn("different connected components", messages.errors[0])
        dijkstra = vtkDijkstraGraphGeodesicPath()
        dijkstra.SetInputConnection(two.GetOutputPort())
        dijkstra.SetStartVertex(0)
        dijkstra.SetEndVertex(last)
        dijkstra.Update()
        self.assert_empty(dijkstra.GetOutput())
        markers = geodesic.GetWaypointMarkersOutput()
        self.assertIsNotNone(markers.GetPoints())
        self.assertEqual(markers.GetNumberOfPoints(), 0)

    def test_lines_only(self):
        data = self.polydata([(0, 0, 0), (1, 0, 0)], [(0, 1)], lines=True)
        self.assert_one_error(data, 0, 1, "lines_only", "has no polygons or triangle strips")

    def test_polygon_naming_a_missing_point(self):
        """A quad whose fourth point does not exist (or is negative): the ear
        cut would read its coordinates; the error names the point instead."""
        for missing in (100000, -100000000):
            data = self.polydata([(i, j, 0) for j in range(3) for i in range(3)],
                                 [(0, 1, 4, 3), (1, 2, 5, missing)])
            self.assert_one_error(data, 0, 4, "polygon_missing_point", str(missing))

    def test_bad_vertex_then_fixed(self):
        sphere = sphere_source(1.0, 16, 8)
        sphere.Update()
        n = sphere.GetOutput().GetNumberOfPoints()
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputConnection(sphere.GetOutputPort())
        geodesic.SetStartVertex(-5)
        geodesic.SetEndVertex(1)
        output, messages = self.run_filter(geodesic, "bad_vertex")
        self.assert_empty(output)
        self.assertIn("StartVertex = -5 is not a point id of the input (valid ids: 0 to %d)" % (n - 1),
                      messages.errors[0])
        geodesic.SetStartVertex(0)
        output, messages = self.run_filter(geodesic, "bad_vertex_fixed")
        self.assertEqual(messages.errors, [])
        check_path(self, output, sphere.GetOutput())

    def test_nan_waypoint(self):
        geodesic = vtkSurfaceGeodesicPath()
        sphere = sphere_source(1.0, 16, 8)  # keep the source alive while connected
        geodesic.SetInputConnection(sphere.GetOutputPort())
        geodesic.AddWaypoint(1, 0, 0)
        geodesic.AddWaypoint(0, math.nan, 0)
        output, messages = self.run_filter(geodesic, "nan_waypoint")
        self.assert_empty(output)
        self.assertIn("Waypoints point 1 = (0, nan, 0) is not a finite coordinate",
                      messages.errors[0])

    def test_single_waypoint_id(self):
        geodesic = vtkSurfaceGeodesicPath()
        sphere = sphere_source(1.0, 16, 8)  # keep the source alive while connected
        geodesic.SetInputConnection(sphere.GetOutputPort())
        geodesic.AddWaypointId(3)
        output, messages = self.run_filter(geodesic, "single_waypoint")
        self.assert_empty(output)
        self.assertIn("WaypointIds gives 1 waypoint; a path needs at least two", messages.errors[0])


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
