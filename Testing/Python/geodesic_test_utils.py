"""Shared helpers of the Python tests of vtkSurfaceGeodesicPath."""
import math
import os

from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import VTK_POLY_LINE
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

OUTPUT_DIR = os.environ.get("SURFACEGEODESICS_TEST_OUTPUT_DIR", ".")


def output_path(name):
    os.makedirs(OUTPUT_DIR, exist_ok=True)
    return os.path.join(OUTPUT_DIR, name)


def sphere_source(radius=1.0, theta=64, phi=32):
    sphere = vtkSphereSource()
    sphere.SetRadius(radius)
    sphere.SetThetaResolution(theta)
    sphere.SetPhiResolution(phi)
    return sphere


def on_sphere(latitude, longitude, r=1.0):
    la, lo = math.radians(latitude), math.radians(longitude)
    return (r * math.cos(la) * math.cos(lo), r * math.cos(la) * math.sin(lo), r * math.sin(la))


def great_circle(a, b, r=1.0):
    na = math.sqrt(sum(x * x for x in a))
    nb = math.sqrt(sum(x * x for x in b))
    c = sum(x * y for x, y in zip(a, b)) / (na * nb)
    return r * math.acos(max(-1.0, min(1.0, c)))


def write_and_read(algorithm, name):
    """algorithm -> vtkXMLPolyDataWriter -> file -> vtkXMLPolyDataReader."""
    path = output_path(name)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(algorithm.GetOutputPort())
    writer.SetFileName(path)
    # Inline binary: with Debian 12's expat (2.5.0-1+deb12u5) VTK 9.2's reader
    # rejects the default base64-encoded appended data.
    writer.SetDataModeToBinary()
    if writer.Write() != 1:
        raise RuntimeError("could not write " + path)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return None if array is None else array.GetTuple1(0)


class Messages:
    """Captures ErrorEvent/WarningEvent text of a VTK object."""

    def __init__(self, obj):
        self.errors = []
        self.warnings = []
        obj.AddObserver(vtkCommand.ErrorEvent, self._on_error)
        obj.AddObserver(vtkCommand.WarningEvent, self._on_warning)

    def _on_error(self, caller, event, text=None):
        self.errors.append(text)

    def _on_warning(self, caller, event, text=None):
        self.warnings.append(text)

    # Makes VTK pass the message text as the callback's third argument.
    _on_error.CallDataType = VTK_STRING
    _on_warning.CallDataType = VTK_STRING


def check_path(test, path, surface, cells=1):
    """What every non-empty output satisfies (see Testing/Cxx/FilterTestUtilities)."""
    n = path.GetNumberOfPoints()
    test.assertGreaterEqual(n, 2)
    test.assertEqual(path.GetNumberOfCells(), cells)
    for c in range(cells):
        test.assertEqual(path.GetCellType(c), VTK_POLY_LINE)
    test.assertEqual(path.GetPoints().GetDataType(), VTK_DOUBLE)
    pd = path.GetPointData()
    for name, comps in (("ArcLength", 1), ("ElementType", 1), ("ElementId", 1),
                        ("ElementVertices", 3), ("ParametricCoordinates", 3)):
        array = pd.GetArray(name)
        test.assertIsNotNone(array, name)
        test.assertEqual(array.GetNumberOfTuples(), n, name)
        test.assertEqual(array.GetNumberOfComponents(), comps, name)
    length = field(path, "GeodesicLength")
    test.assertAlmostEqual(pd.GetArray("ArcLength").GetTuple1(n - 1), length, delta=1e-12 * max(1, length))
    vertices = pd.GetArray("ElementVertices")
    weights = pd.GetArray("ParametricCoordinates")
    for i in range(n):
        t = int(pd.GetArray("ElementType").GetTuple1(i))
        test.assertIn(t, (0, 1, 2))
        x = path.GetPoint(i)
        s = [0.0, 0.0, 0.0]
        for k in range(t + 1):
            p = surface.GetPoint(int(vertices.GetComponent(i, k)))
            w = weights.GetComponent(i, k)
            s = [s[j] + w * p[j] for j in range(3)]
        for j in range(3):
            test.assertAlmostEqual(s[j], x[j], delta=1e-9)
