"""Renders a Data/ mesh with its Surface Geodesic Path (pvbatch under Xvfb)
and checks that the saved PNG is a real picture of the path.

Run as: xvfb-run -a -s "-screen 0 1024x768x24" pvbatch TestPluginRender.py
MESH.vtp OUTPUT_DIR (the plugin library in SURFACEGEODESICS_PLUGIN).

The path is drawn as a pure red, unlit tube over a grey surface; the test
saves OUTPUT_DIR/plugin-render.png and, with the path hidden,
OUTPUT_DIR/plugin-render-nopath.png, reads both back with vtkPNGReader and
checks: the size; not blank (the surface covers a good part of the picture,
which has many distinct colours); pure red pixels present with the path and
absent without it; and red pixels where the camera projects the path's first,
middle and last points.
"""
import math
import os
import sys

from paraview import servermanager
from paraview import simple as pvs
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
import numpy

WIDTH, HEIGHT = 800, 600
BACKGROUND = [0.1, 0.1, 0.18]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def read_png(filename):
    """The picture as a HEIGHT x WIDTH x 3 uint8 array, row 0 at the bottom
    (VTK's image origin, like display coordinates)."""
    reader = vtkPNGReader()
    reader.SetFileName(filename)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    pixels = vtk_to_numpy(scalars).reshape(ny, nx, scalars.GetNumberOfComponents())
    return pixels[:, :, :3].astype(int)


def red_mask(pixels):
    return (pixels[:, :, 0] >= 200) & (pixels[:, :, 1] <= 50) & (pixels[:, :, 2] <= 50)


def main():
    mesh, output_dir = sys.argv[1], sys.argv[2]
    pvs.LoadPlugin(os.environ["SURFACEGEODESICS_PLUGIN"], remote=False)

    surface = pvs.XMLPolyDataReader(FileName=[mesh])
    # Updated first, so that the filter's defaults (two far-apart points of
    # the largest piece, read by the property domains) come from its data.
    surface.UpdatePipeline()
    bounds = surface.GetDataInformation().GetBounds()
    path = pvs.SurfaceGeodesicPath(Input=surface)
    from surfacegeodesics import vtkSurfaceGeodesicPath
    direct = vtkSurfaceGeodesicPath()
    direct.SetInputData(servermanager.Fetch(surface))
    check(list(path.StartPoint) == list(direct.GetDefaultStartPoint()) and
          list(path.EndPoint) == list(direct.GetDefaultEndPoint()) and
          list(path.StartPoint) != list(path.EndPoint),
          "the default endpoints are the filter's: %s %s"
          % (list(path.StartPoint), list(path.EndPoint)))
    path.UpdatePipeline()
    path_data = servermanager.Fetch(path)
    n = path_data.GetNumberOfPoints()
    check(n > 2, "the path has points: %d" % n)
    diagonal = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    tube = pvs.Tube(Input=path, Radius=0.006 * diagonal, NumberofSides=16)

    view = pvs.CreateView("RenderView")
    view.ViewSize = [WIDTH, HEIGHT]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = BACKGROUND
    surface_display = pvs.Show(surface, view)
    surface_display.ColorArrayName = ['POINTS', '']  # solid colour
    surface_display.DiffuseColor = [0.75, 0.75, 0.75]
    surface_display.AmbientColor = [0.75, 0.75, 0.75]
    tube_display = pvs.Show(tube, view)
    tube_display.ColorArrayName = ['POINTS', '']
    # Unlit pure red: every path pixel is (255, 0, 0) up to antialiasing.
    tube_display.AmbientColor = [1.0, 0.0, 0.0]
    tube_display.DiffuseColor = [1.0, 0.0, 0.0]
    tube_display.Ambient = 1.0
    tube_display.Diffuse = 0.0
    tube_display.Specular = 0.0

    # Oblique view from the front, above.
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    view.CameraFocalPoint = center
    view.CameraPosition = [center[0], center[1] - 1.2 * diagonal, center[2] + 1.0 * diagonal]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera(False)
    pvs.Render(view)

    with_path = os.path.join(output_dir, "plugin-render.png")
    without_path = os.path.join(output_dir, "plugin-render-nopath.png")
    for filename in (with_path, without_path):
        if os.path.exists(filename):
            os.remove(filename)
    pvs.SaveScreenshot(with_path, view, ImageResolution=[WIDTH, HEIGHT])
    # Where the camera puts the path's first, middle and last points.
    renderer = view.GetRenderer()
    projected = []
    for i in (0, n // 2, n - 1):
        x = path_data.GetPoint(i)
        renderer.SetWorldPoint(x[0], x[1], x[2], 1.0)
        renderer.WorldToDisplay()
        projected.append(renderer.GetDisplayPoint()[:2])
    pvs.Hide(tube, view)
    pvs.Render(view)
    pvs.SaveScreenshot(without_path, view, ImageResolution=[WIDTH, HEIGHT])

    check(os.path.exists(with_path) and os.path.getsize(with_path) > 10000,
          "%s written (%d bytes)" % (with_path, os.path.getsize(with_path)
                                      if os.path.exists(with_path) else 0))
    pixels = read_png(with_path)
    plain = read_png(without_path)
    print("picture %dx%d" % (pixels.shape[1], pixels.shape[0]))
    check(pixels.shape[:2] == (HEIGHT, WIDTH) and plain.shape[:2] == (HEIGHT, WIDTH),
          "pictures are %dx%d: %s, %s" % (WIDTH, HEIGHT, pixels.shape, plain.shape))

    background = numpy.array([round(255 * c) for c in BACKGROUND])
    not_background = (numpy.abs(pixels - background).sum(axis=2) > 6).mean()
    colours = len(numpy.unique(pixels.reshape(-1, 3), axis=0))
    red = red_mask(pixels)
    print("not background: %.1f%% of the picture, %d colours, %d red pixels (%d without "
          "the path)" % (100 * not_background, colours, red.sum(), red_mask(plain).sum()))
    check(not_background > 0.15, "the surface covers the picture: %.3f" % not_background)
    check(colours > 50, "shaded, not flat: %d colours" % colours)
    check(red.sum() > 300, "the red path is drawn: %d red pixels" % red.sum())
    check(red.sum() < 0.2 * WIDTH * HEIGHT, "the red is a path, not everything: %d" % red.sum())
    check(red_mask(plain).sum() == 0, "no red without the path: %d" % red_mask(plain).sum())
    for label, (px, py) in zip(("first", "middle", "last"), projected):
        x0, x1 = max(0, int(px) - 6), min(WIDTH, int(px) + 7)
        y0, y1 = max(0, int(py) - 6), min(HEIGHT, int(py) + 7)
        near = red[y0:y1, x0:x1].sum() if x0 < x1 and y0 < y1 else 0
        print("%s path point at pixel (%.0f, %.0f): %d red pixels within 6" % (label, px, py, near))
        check(near > 0, "red pixels where the %s path point projects (%.0f, %.0f)"
              % (label, px, py))


main()
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
