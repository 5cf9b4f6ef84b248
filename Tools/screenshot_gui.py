"""Startup script of the paraview GUI for Tools/make-screenshots.sh (runs
inside `paraview --script=...` with the SurfaceGeodesics plugin loaded).

Opens the mesh SURFACEGEODESICS_SHOT_MESH (e.g. Data/terrain.vtp), applies
Surface Geodesic Path between the surface points nearest to (x, y) = (0.5, 8.0)
and (9.5, 3.5) (the demo's endpoints on the terrain; on another mesh, the
corners of its bounds), draws the path as a thick red line, leaves the filter
active so that the Properties panel shows its properties and the render view
its two point handles, saves the render view with SaveScreenshot to
SURFACEGEODESICS_SHOT_VIEW, and finally writes SURFACEGEODESICS_SHOT_READY so
that the caller knows when to grab the screen. Errors go to the READY file too
(the GUI does not turn a script error into an exit code).
"""
import math
import os
import traceback


def nearest_surface_point(data, x, y):
    best, best_d = None, float("inf")
    for i in range(data.GetNumberOfPoints()):
        p = data.GetPoint(i)
        d = (p[0] - x) ** 2 + (p[1] - y) ** 2
        if d < best_d:
            best, best_d = p, d
    return list(best)


def run():
    import paraview.simple as pvs
    from paraview import servermanager

    mesh = os.environ["SURFACEGEODESICS_SHOT_MESH"]  # no __file__ in a GUI --script
    surface = pvs.XMLPolyDataReader(registrationName=os.path.basename(mesh), FileName=[mesh])
    surface.UpdatePipeline()
    view = pvs.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    surface_display = pvs.Show(surface, view)
    surface_display.ColorArrayName = ["POINTS", ""]
    surface_display.DiffuseColor = [0.82, 0.82, 0.80]
    surface_display.AmbientColor = [0.82, 0.82, 0.80]

    path = pvs.SurfaceGeodesicPath(registrationName="SurfaceGeodesicPath1", Input=surface)
    b = surface.GetDataInformation().GetBounds()
    if os.path.basename(mesh) == "terrain.vtp":
        data = servermanager.Fetch(surface)
        path.StartPoint = nearest_surface_point(data, 0.5, 8.0)
        path.EndPoint = nearest_surface_point(data, 9.5, 3.5)
    path_display = pvs.Show(path, view)
    path_display.ColorArrayName = ["POINTS", ""]
    path_display.DiffuseColor = [0.9, 0.1, 0.05]
    path_display.AmbientColor = [0.9, 0.1, 0.05]
    path_display.LineWidth = 5.0
    path_display.RenderLinesAsTubes = 1

    center = [0.5 * (b[2 * i] + b[2 * i + 1]) for i in range(3)]
    diagonal = math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
    direction = [0.35, -0.75, 0.75]
    norm = math.sqrt(sum(d * d for d in direction))
    view.CameraFocalPoint = center
    view.CameraPosition = [c + 2.0 * diagonal * d / norm for c, d in zip(center, direction)]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera(False)
    view.GetActiveCamera().Zoom(1.3)
    pvs.SetActiveSource(path)
    pvs.Render(view)

    length = servermanager.Fetch(path).GetFieldData().GetArray("GeodesicLength").GetValue(0)
    shot = os.environ.get("SURFACEGEODESICS_SHOT_VIEW")
    if shot:
        pvs.SaveScreenshot(shot, view, ImageResolution=[1200, 800])
    return "ready: GeodesicLength %.12f StartPoint %s EndPoint %s" % (
        length, list(path.StartPoint), list(path.EndPoint))


try:
    message = run()
except Exception:
    message = "FAILED\n" + traceback.format_exc()
ready = os.environ.get("SURFACEGEODESICS_SHOT_READY")
if ready:
    with open(ready, "w") as f:
        f.write(message + "\n")
