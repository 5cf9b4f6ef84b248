"""Checks the path the GUI test saved (run-gui-test.sh, after paraview exits):
gui-path.vtk, the output of Surface Geodesic Path applied from the Filters
menu with its defaults, against the Python wrapping of the filter on the same
mesh between the filter's default endpoints (the panel's defaults: two
far-apart points of the largest piece).

Run as: /usr/bin/python3 TestPluginGuiCheck.py MESH.vtp gui-path.vtk, with
the surfacegeodesics package on PYTHONPATH.
"""
import math
import sys

from surfacegeodesics import vtkSurfaceGeodesicPath
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

mesh, saved = sys.argv[1], sys.argv[2]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


reader = vtkPolyDataReader()
reader.SetFileName(saved)
reader.Update()
gui = reader.GetOutput()

surface = vtkXMLPolyDataReader()
surface.SetFileName(mesh)
surface.Update()
direct = vtkSurfaceGeodesicPath()
direct.SetInputConnection(surface.GetOutputPort())
direct.UseCoordinatesOn()
direct.SetStartPoint(direct.GetDefaultStartPoint())
direct.SetEndPoint(direct.GetDefaultEndPoint())
direct.Update()
expected = direct.GetOutput()

array = gui.GetFieldData().GetArray("GeodesicLength")
length = array.GetValue(0) if array is not None else float("nan")
want = expected.GetFieldData().GetArray("GeodesicLength").GetValue(0)
print("GUI (Filters menu, defaults): GeodesicLength %.12f, %d points; "
      "Python wrapping: %.12f, %d points"
      % (length, gui.GetNumberOfPoints(), want, expected.GetNumberOfPoints()))
check(math.fabs(length - want) <= 1e-9 * want, "lengths agree: %r vs %r" % (length, want))
check(gui.GetNumberOfPoints() == expected.GetNumberOfPoints(), "same number of points")
check(gui.GetNumberOfCells() == 1 and gui.GetCellType(0) == 4, "one VTK_POLY_LINE")
for name in ("ArcLength", "ElementType", "ElementId", "ElementVertices", "ParametricCoordinates"):
    check(gui.GetPointData().GetArray(name) is not None, "point array %s saved" % name)
first = [gui.GetPoint(0)[k] - expected.GetPoint(0)[k] for k in range(3)]
check(math.sqrt(sum(x * x for x in first)) < 1e-12, "same first point")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
