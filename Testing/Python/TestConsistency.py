"""The Python wrapping gives the same path as the C++ test that wrote
reference_cxx.vtp (Testing/Cxx, test Reference.WritesPathForPython), to the
last bits: same settings, same library."""
import os
import sys
import unittest

from surfacegeodesics import vtkSurfaceGeodesicPath
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from geodesic_test_utils import check_path, field, output_path, sphere_source


class ConsistencyTest(unittest.TestCase):
    def test_matches_the_cxx_run(self):
        reference_file = output_path("reference_cxx.vtp")
        self.assertTrue(os.path.exists(reference_file), reference_file + " (run the C++ tests)")
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(reference_file)
        reader.Update()
        reference = reader.GetOutput()

        sphere = sphere_source(1.0, 48, 24)
        geodesic = vtkSurfaceGeodesicPath()
        geodesic.SetInputConnection(sphere.GetOutputPort())
        geodesic.UseCoordinatesOn()
        geodesic.SetStartPoint(0.8, -0.3, 0.5)
        geodesic.SetEndPoint(-0.6, 0.7, -0.4)
        geodesic.Update()
        path = geodesic.GetOutput()
        check_path(self, path, sphere.GetOutput())

        for name in ("GeodesicLength", "InitialPathLength", "Iterations", "LocallyShortest"):
            self.assertEqual(field(path, name), field(reference, name), name)
        self.assertEqual(path.GetNumberOfPoints(), reference.GetNumberOfPoints())
        for i in range(path.GetNumberOfPoints()):
            self.assertEqual(path.GetPoint(i), reference.GetPoint(i))
        for name in ("ElementType", "ElementId"):
            a = path.GetPointData().GetArray(name)
            b = reference.GetPointData().GetArray(name)
            self.assertEqual([a.GetTuple1(i) for i in range(a.GetNumberOfTuples())],
                             [b.GetTuple1(i) for i in range(b.GetNumberOfTuples())], name)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
