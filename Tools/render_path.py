"""Renders a surface mesh and a geodesic path on it to a PNG (pvbatch script).

    xvfb-run -a -s "-screen 0 1024x768x24" pvbatch Tools/render_path.py \\
        Data/terrain.vtp build/demo/path.vtp build/demo/path.png

The surface is drawn light grey and smooth-shaded, the path as a thick
coloured tube, its first and last points as spheres (green start, blue end),
and the lengths from the path's field data (written by vtkSurfaceGeodesicPath)
as a caption; --compare adds a second path (e.g. the initial edge path) as a
thin dark tube. Needs nothing but ParaView: no plugin is loaded.
"""

import argparse
import math
import sys

from paraview import servermanager
from paraview.simple import (GenerateSurfaceNormals, GetActiveViewOrCreate,
                             OpenDataFile, SaveScreenshot, Show, Sphere, Text, Triangulate,
                             Tube, ExtractSurface)


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", help="surface mesh (.vtp .vtk .stl .obj .ply)")
    parser.add_argument("path", help="path polyline written by geodesic-path (.vtp)")
    parser.add_argument("png", help="output picture")
    parser.add_argument("--compare", metavar="PATH2",
                        help="a second path (e.g. from geodesic-path --initial), drawn thin and dark")
    parser.add_argument("--size", type=int, nargs=2, default=[1024, 768], metavar=("W", "H"))
    parser.add_argument("--view", choices=["oblique", "top"], default="oblique",
                        help="camera direction (default: oblique, from the front above)")
    parser.add_argument("--title", default=None, help="caption (default: the path's lengths)")
    return parser.parse_args()


def field_value(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array is not None and array.GetNumberOfTuples() else None


def main():
    args = parse_arguments()
    mesh = OpenDataFile(args.mesh)
    path = OpenDataFile(args.path)
    other = OpenDataFile(args.compare) if args.compare else None
    for name, source in ((args.mesh, mesh), (args.path, path), (args.compare, other)):
        if name and source is None:
            sys.stderr.write("render_path.py: cannot open %s\n" % name)
            return 1
    path_data = servermanager.Fetch(path)
    if path_data is None or path_data.GetNumberOfPoints() < 2:
        sys.stderr.write("render_path.py: %s holds no path (fewer than two points)\n" % args.path)
        return 1

    surface = GenerateSurfaceNormals(Input=Triangulate(Input=ExtractSurface(Input=mesh)))
    surface.FeatureAngle = 60.0
    surface.UpdatePipeline()
    bounds = surface.GetDataInformation().GetBounds()
    diagonal = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    radius = 0.003 * diagonal

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(args.size)
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]

    surface_display = Show(surface, view)
    surface_display.ColorArrayName = ['POINTS', '']  # solid colour
    surface_display.DiffuseColor = [0.82, 0.82, 0.80]
    surface_display.AmbientColor = [0.82, 0.82, 0.80]
    surface_display.Specular = 0.0

    tube = Tube(Input=path)
    tube.Radius = radius
    tube.NumberofSides = 16
    tube.Capping = 1
    tube_display = Show(tube, view)
    tube_display.ColorArrayName = ['POINTS', '']  # solid colour
    tube_display.DiffuseColor = [0.85, 0.15, 0.10]
    tube_display.AmbientColor = [0.85, 0.15, 0.10]
    tube_display.Specular = 0.3

    if other is not None:
        other_tube = Tube(Input=other)
        other_tube.Radius = 0.55 * radius
        other_tube.NumberofSides = 12
        other_display = Show(other_tube, view)
        other_display.ColorArrayName = ['POINTS', '']  # solid colour
        other_display.DiffuseColor = [0.15, 0.15, 0.15]
        other_display.AmbientColor = [0.15, 0.15, 0.15]

    ends = [(path_data.GetPoint(0), [0.10, 0.65, 0.20]),
            (path_data.GetPoint(path_data.GetNumberOfPoints() - 1), [0.15, 0.30, 0.85])]
    for center, color in ends:
        ball = Sphere(Center=list(center), Radius=3.0 * radius,
                      ThetaResolution=32, PhiResolution=16)
        ball_display = Show(ball, view)
        ball_display.ColorArrayName = ['POINTS', '']  # solid colour
        ball_display.DiffuseColor = color
        ball_display.AmbientColor = color

    length = field_value(path_data, "GeodesicLength")
    initial = field_value(path_data, "InitialPathLength")
    caption = args.title
    if caption is None and length is not None:
        caption = "geodesic path (red): length %.6g" % length
        if initial is not None:
            caption += "      shortest edge path%s: length %.6g" % (
                " (black)" if other is not None else "", initial)
    if caption:
        text_display = Show(Text(Text=caption), view)
        text_display.Color = [0.1, 0.1, 0.1]
        text_display.FontSize = 14
        text_display.WindowLocation = "Upper Center"

    center = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
    direction = [0.0, 0.0, 1.0] if args.view == "top" else [0.35, -0.75, 0.75]
    norm = math.sqrt(sum(d * d for d in direction))
    camera = view.GetActiveCamera()
    camera.SetFocalPoint(center)
    camera.SetPosition([c + 2.0 * diagonal * d / norm for c, d in zip(center, direction)])
    camera.SetViewUp([0.0, 1.0, 0.0] if args.view == "top" else [0.0, 0.0, 1.0])
    view.ResetCamera(False)
    camera.Zoom(1.25)

    SaveScreenshot(args.png, view, ImageResolution=list(args.size))
    print("render_path.py: wrote %s" % args.png)
    return 0


if __name__ == "__main__":
    # sys.exit() after rendering makes pvbatch fail with GLXBadContext at
    # exit under Xvfb: exit explicitly only on errors (they come before any
    # view exists) and let pvbatch finish normally otherwise.
    status = main()
    if status:
        sys.exit(status)
