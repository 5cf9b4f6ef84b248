"""pvpython/pvbatch: the plugin's first Apply on inputs that used to fail or
hide the result. A Contour of the Wavelet source at 150 has 11 pieces: the
corners of its bounds (the old defaults) lie near different pieces, the
defaults now lie on the largest and give a path. The unstructured grid of a
Clip works through its outer surface. The Length Annotation output (port 1)
holds the text the render view shows.
"""
import math
import os

from paraview import servermanager
from paraview.simple import Clip, Contour, LoadPlugin, Wavelet

failures = []


def check(condition, message):
    print(("ok: " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


LoadPlugin(os.environ["SURFACEGEODESICS_PLUGIN"], remote=False, ns=globals())

wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
contour.UpdatePipeline()
path = SurfaceGeodesicPath(Input=contour)  # noqa: F821 (defined by LoadPlugin)
path.UpdatePipeline()
data = servermanager.Fetch(path)
check(data.GetNumberOfPoints() > 2, "the defaults give a path on the 11-piece contour (%d points)"
      % data.GetNumberOfPoints())
length = data.GetFieldData().GetArray("GeodesicLength").GetValue(0)
start, end = list(path.StartPoint), list(path.EndPoint)
straight = math.dist(start, end)
check(straight > 20.0, "the default endpoints are far apart: %s, %s (%.3f)" % (start, end, straight))
check(length >= straight, "the path is not shorter than the straight segment: %.6f" % length)

annotation = servermanager.Fetch(path, idx=1)
text = annotation.GetColumnByName("Text").GetValue(0)
check(text == "Geodesic length: %.6g (certified globally shortest)" % length,
      "the Length Annotation output says the length: %r" % text)
path.ShowLengthAnnotation = 0
path.UpdatePipeline()
text = servermanager.Fetch(path, idx=1).GetColumnByName("Text").GetValue(0)
check(text == "", "Show Length Annotation off empties it: %r" % text)

# An unstructured grid (Clip of the Wavelet): its outer surface.
clip = Clip(Input=wavelet)
clip.UpdatePipeline()
check(clip.GetDataInformation().GetDataSetTypeAsString() == "vtkUnstructuredGrid",
      "Clip gives an unstructured grid")
grid_path = SurfaceGeodesicPath(Input=clip)  # noqa: F821
grid_path.UpdatePipeline()
grid_data = servermanager.Fetch(grid_path)
check(grid_data.GetNumberOfPoints() > 2, "a path over the clipped grid's surface (%d points)"
      % grid_data.GetNumberOfPoints())
ids = grid_data.GetPointData().GetArray("ElementVertices")
n_grid = clip.GetDataInformation().GetNumberOfPoints()
check(ids is not None and ids.GetRange(0)[0] >= 0 and
      max(ids.GetRange(c)[1] for c in range(3)) < n_grid,
      "ElementVertices are point ids of the grid (fewer than %d)" % n_grid)

if failures:
    raise SystemExit("%d check(s) failed" % len(failures))
print("passed")
