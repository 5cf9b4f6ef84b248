"""Loads the SurfaceGeodesics plugin in pvpython or pvbatch, applies Surface
Geodesic Path to Sphere(), and checks the output against geometry and against
the Python wrapping of the same filter (surfacegeodesics, on PYTHONPATH).

Run as: pvpython|pvbatch TestPluginSphere.py, with SURFACEGEODESICS_PLUGIN set
to the plugin library.
"""
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def on_sphere(latitude, longitude, r):
    la, lo = math.radians(latitude), math.radians(longitude)
    return [r * math.cos(la) * math.cos(lo), r * math.cos(la) * math.sin(lo), r * math.sin(la)]


plugin = os.environ["SURFACEGEODESICS_PLUGIN"]
LoadPlugin(plugin, remote=False, ns=globals())
check("SurfaceGeodesicPath" in globals(), "LoadPlugin defines SurfaceGeodesicPath")

radius = 1.0
sphere = Sphere(Radius=radius, ThetaResolution=64, PhiResolution=32)
sphere.UpdatePipeline()
path = SurfaceGeodesicPath(Input=sphere)

# Defaults: two far-apart vertices of the (one) piece, here the poles (the
# sphere source's points 1 and 0): a path of about half the circumference.
check(list(path.StartPoint) == [0.0, 0.0, -radius],
      "StartPoint defaults to the south pole: %s" % list(path.StartPoint))
check(list(path.EndPoint) == [0.0, 0.0, radius],
      "EndPoint defaults to the north pole: %s" % list(path.EndPoint))
path.UpdatePipeline()
data = servermanager.Fetch(path)
length = data.GetFieldData().GetArray("GeodesicLength").GetValue(0)
print("default endpoints: GeodesicLength %.12f, %d points" % (length, data.GetNumberOfPoints()))
check(abs(length - math.pi * radius) < 0.01 * math.pi * radius,
      "default path is about half a great circle: %r" % length)

# Two points at latitude 45 degrees, 90 degrees apart: great circle pi/3.
a, b = on_sphere(45, 0, radius), on_sphere(45, 90, radius)
path.StartPoint = a
path.EndPoint = b
path.UpdatePipeline()
data = servermanager.Fetch(path)
n = data.GetNumberOfPoints()
length = data.GetFieldData().GetArray("GeodesicLength").GetValue(0)
print("latitude 45: GeodesicLength %.12f, %d points" % (length, n))
check(length <= math.pi / 3 * radius + 1e-9, "not longer than the great circle: %r" % length)
check(length > 0.99 * math.pi / 3 * radius, "close to the great circle: %r" % length)
check(n > 2 and data.GetNumberOfCells() == 1 and data.GetCellType(0) == 4,
      "one VTK_POLY_LINE over %d points" % n)
check(path.GetDataInformation().GetNumberOfPoints() == n, "data information agrees on the points")
initial = data.GetFieldData().GetArray("InitialPathLength").GetValue(0)
check(length <= initial + 1e-12, "not longer than the edge path")
for name in ("ArcLength", "ElementType", "ElementId", "ElementVertices", "ParametricCoordinates"):
    array = data.GetPointData().GetArray(name)
    check(array is not None and array.GetNumberOfTuples() == n, name + " has one tuple per point")
arc = data.GetPointData().GetArray("ArcLength")
check(abs(arc.GetValue(n - 1) - length) < 1e-12, "ArcLength ends at GeodesicLength")
check(path.FieldData["GeodesicLength"].GetRange()[0] == length, "field data information")

# The same filter through the Python wrapping gives the same path.
from surfacegeodesics import vtkSurfaceGeodesicPath
from vtkmodules.vtkFiltersSources import vtkSphereSource

source = vtkSphereSource()
source.SetRadius(radius)
source.SetThetaResolution(64)
source.SetPhiResolution(32)
direct = vtkSurfaceGeodesicPath()
direct.SetInputConnection(source.GetOutputPort())
direct.UseCoordinatesOn()
direct.SetStartPoint(a)
direct.SetEndPoint(b)
direct.Update()
check(direct.GetOutput().GetFieldData().GetArray("GeodesicLength").GetValue(0) == length,
      "pvpython plugin and Python wrapping agree")
check(direct.GetOutput().GetNumberOfPoints() == n, "same number of points")

# Vertex ids instead of coordinates: pole to pole.
path.UseCoordinates = 0
path.StartVertex = 0
path.EndVertex = 1
path.UpdatePipeline()
data = servermanager.Fetch(path)
length = data.GetFieldData().GetArray("GeodesicLength").GetValue(0)
print("poles: GeodesicLength %.12f" % length)
check(length <= math.pi * radius + 1e-9 and length > 0.998 * math.pi * radius,
      "pole to pole is about pi r: %r" % length)

# Back from the south pole. Pole to pole has many local geodesics (one
# between each pair of meridians, and slanted ones that cross meridians), whose
# lengths differ in the 9th digit: the way back need not be the way there.
path.StartVertex = 1
path.EndVertex = 0
path.UpdatePipeline()
back = servermanager.Fetch(path).GetFieldData().GetArray("GeodesicLength").GetValue(0)
check(abs(back - length) < 1e-8 * length, "back from the south pole: %r" % back)

# Waypoint ids (a repeatable property) take precedence over the vertex pair;
# each leg is relaxed as on its own.
path.WaypointIds = [0, 1, 0]
path.UpdatePipeline()
data = servermanager.Fetch(path)
round_trip = data.GetFieldData().GetArray("GeodesicLength").GetValue(0)
check(abs(round_trip - (length + back)) < 1e-12,
      "pole, pole, pole is there and back: %r" % round_trip)
path.WaypointIds = []

# The optional Waypoints input: a Line whose 3 points are the waypoints
# (the middle one is inside the sphere and is projected to the surface).
line = Line(Point1=on_sphere(10, 0, radius), Point2=on_sphere(10, 90, radius), Resolution=2)
path.Waypoints = line
path.SplitLegs = 1
path.UpdatePipeline()
data = servermanager.Fetch(path)
length = data.GetFieldData().GetArray("GeodesicLength").GetValue(0)
print("Waypoints input: GeodesicLength %.12f, %d cells" % (length, data.GetNumberOfCells()))
check(data.GetNumberOfCells() == 2, "one polyline per leg")
mid = data.GetPoint(data.GetCell(0).GetPointIds().GetId(data.GetCell(0).GetNumberOfPoints() - 1))
# The middle waypoint is the closest surface point to the line's midpoint
# (vtkCellLocator on the same sphere mesh, built by `source` above).
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkCellLocator

source.Update()
locator = vtkCellLocator()
locator.SetDataSet(source.GetOutput())
locator.BuildLocator()
midpoint = servermanager.Fetch(line).GetPoint(1)  # as the filter sees it (float points)
closest = [0.0, 0.0, 0.0]
locator.FindClosestPoint(midpoint, closest, reference(0), reference(0), reference(0.0))
check(all(abs(m - c) < 1e-9 for m, c in zip(mid, closest)),
      "middle waypoint %s is the surface point closest to the line's midpoint %s" % (mid, closest))
# Each leg is at most the great circle between its ends' radial projections,
# up to the mesh: within 1%.
unit = [[x / math.sqrt(sum(y * y for y in p)) for x in p]
        for p in (on_sphere(10, 0, 1), mid, on_sphere(10, 90, 1))]
gc = sum(math.acos(max(-1.0, min(1.0, sum(x * y for x, y in zip(unit[i], unit[i + 1])))))
         for i in range(2)) * radius
check(abs(length - gc) < 0.01 * gc, "legs follow great circles: %r vs %r" % (length, gc))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
