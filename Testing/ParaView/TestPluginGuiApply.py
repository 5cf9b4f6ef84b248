"""The GUI test a person would do, under Xvfb (see run-gui-apply-test.sh):
start paraview with the plugin and spot.obj (the file as it is: the OBJ
reader gives a triangle soup), Apply the reader and Surface Geodesic Path
(TestPluginGuiApply.xml plays the clicks), then, like a user, move the mouse
over the surface and press P (xdotool) so that the active handle jumps there,
and Apply again. Screenshots of the whole window (ImageMagick's import) are
checked: the path visible on the first Apply (its orange-red, several pixels
wide), the endpoint markers, the length annotation in the view, a new path
after P. The saved path is then compared with geodesic-path on the same file:
the same mesh elements, the length within 1e-7 relative.

Usage: TestPluginGuiApply.py PARAVIEW PLUGIN_DIR MESH OUTPUT_DIR GEODESIC_PATH
Run by /usr/bin/python3 (VTK, numpy and PIL) inside an X server.
"""
import math
import os
import subprocess
import sys
import time

import numpy
from PIL import Image
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

paraview, plugin_dir, mesh, out, cli = sys.argv[1:6]
here = os.path.dirname(os.path.abspath(__file__))
os.makedirs(out, exist_ok=True)
saved = os.path.join(out, "gui-apply-path.vtk")
for name in ("gui-apply-path.vtk", "gui-first-apply.png", "gui-before-pick.png",
             "gui-after-pick.png"):
    if os.path.exists(os.path.join(out, name)):
        os.remove(os.path.join(out, name))
failures = []
PATH_RGB = numpy.array([255, 69, 0])      # pqSurfaceGeodesicPathDisplay's path colour
MARKER_RGB = numpy.array([26, 89, 255])   # and its endpoint colour


def check(condition, message):
    print(("ok: " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


def xdotool(*args):
    return subprocess.run(["xdotool", *[str(a) for a in args]], capture_output=True, text=True,
                          timeout=30).stdout.strip()


def screenshot(name):
    path = os.path.join(out, name)
    subprocess.run(["import", "-window", "root", path], check=True, timeout=30)
    return numpy.asarray(Image.open(path).convert("RGB")).astype(int)


def near(image, rgb, tolerance):
    """Pixels within `tolerance` of a lit shade of `rgb` (tubes are shaded)."""
    difference = numpy.abs(image - rgb).max(axis=2)
    return difference <= tolerance


# The render view's inside (1280x1000 window at 0,0, default layout), without
# its blue frame and the panel's blue selection frames.
VIEW = (310, 206, 1268, 960)


def in_view(mask):
    x0, y0, x1, y1 = VIEW
    inside = numpy.zeros_like(mask)
    inside[y0:y1, x0:x1] = mask[y0:y1, x0:x1]
    return inside


def path_mask(image):
    # Shaded orange-red: red high, green well below it, blue low.
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    return in_view((r > 150) & (g < 0.6 * r) & (g > 0.1 * r) & (b < 60))


def marker_mask(image):
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    return in_view((b > 120) & (r < 0.45 * b) & (r > 0.03 * b) & (g < 0.75 * b) & (g > 0.2 * b))


def thick(mask):
    """Pixels whose 3x3 neighbourhood is all in the mask: a line >= 3 px wide."""
    inner = mask[1:-1, 1:-1].copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            inner &= mask[1 + dy:mask.shape[0] - 1 + dy, 1 + dx:mask.shape[1] - 1 + dx]
    return int(inner.sum())


def surface_pixel(image, view_box, avoid):
    """A pixel of the lit (grey-white) surface, near the middle of the surface
    in the view, away from the path: where a user would point."""
    x0, y0, x1, y1 = view_box
    region = image[y0:y1, x0:x1]
    r, g, b = region[..., 0], region[..., 1], region[..., 2]
    grey = (numpy.abs(r - g) < 14) & (numpy.abs(g - b) < 14) & (r > 150)
    grey &= ~avoid[y0:y1, x0:x1]
    ys, xs = numpy.nonzero(grey)
    if len(xs) == 0:
        return None
    # The surface pixel closest to the centroid of the surface pixels.
    cx, cy = xs.mean(), ys.mean() + 0.15 * (ys.max() - ys.min())  # the body, below the head
    k = numpy.argmin((xs - cx) ** 2 + (ys - cy) ** 2)
    return x0 + int(xs[k]), y0 + int(ys[k])


def read(path):
    reader = vtkPolyDataReader() if path.endswith(".vtk") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def wait_for(condition, seconds, step=0.5):
    deadline = time.time() + seconds
    while time.time() < deadline:
        value = condition()
        if value is not None and value is not False and (
                not isinstance(value, str) or value):
            return value
        time.sleep(step)
    return None


log = open(os.path.join(out, "gui-apply-paraview.log"), "w")
process = subprocess.Popen(
    [paraview, "--dr", "--plugin-search-paths=" + plugin_dir, "--plugins=SurfaceGeodesics",
     "--data=" + mesh, "--test-directory=" + out,
     "--test-script=" + os.path.join(here, "TestPluginGuiApply.xml"), "--exit"],
    stdout=log, stderr=subprocess.STDOUT)
try:
    window = wait_for(lambda: xdotool("search", "--onlyvisible", "--name", "ParaView"), 40)
    check(bool(window), "the paraview window appeared")
    window = window.split()[0] if window else None
    if window:
        xdotool("windowsize", window, 1280, 1000)
        xdotool("windowmove", window, 0, 0)

    # First Apply with the default endpoints: the path is visible at once.
    def first_apply():
        image = screenshot("gui-first-apply.png")
        return image if thick(path_mask(image)) > 100 and marker_mask(image).sum() > 30 else None
    first = wait_for(first_apply, 40)
    check(first is not None, "after the first Apply the path is drawn orange-red and at least "
          "3 px wide, and the endpoints as blue markers")
    if first is None:
        first = screenshot("gui-first-apply.png")
    path_pixels = path_mask(first)
    print("first Apply: %d path pixels (%d inside a 3 px wide line), %d marker pixels"
          % (path_pixels.sum(), thick(path_pixels), marker_mask(first).sum()))
    # The annotation: light text in the top part of the render view.
    top = first[VIEW[1]:VIEW[1] + 45, VIEW[0]:VIEW[2]]
    text_pixels = int(((top.min(axis=2) > 200)).sum())
    check(text_pixels > 300, "the length annotation is drawn at the top of the view (%d light "
          "pixels)" % text_pixels)

    # Point at the surface and press P: the active handle moves there.
    target = surface_pixel(first, VIEW, path_pixels | marker_mask(first))
    check(target is not None, "found a surface pixel to point at")
    before_pick = path_pixels
    if target:
        print("pointing at", target)
        # A click on the background gives the render view the keyboard focus
        # (P is a shortcut of the view), as a user's first click would.
        xdotool("mousemove", VIEW[0] + 40, VIEW[1] + 80)
        xdotool("click", 1)
        time.sleep(0.5)
        xdotool("mousemove", *target)
        time.sleep(1.0)
        before_pick = path_mask(screenshot("gui-before-pick.png"))
        # No window manager under Xvfb: give the window the keyboard focus.
        xdotool("windowfocus", "--sync", window)
        xdotool("key", "p")

    # TestPluginGuiApply.xml presses Apply after its pause; wait for a new path.
    def new_path():
        image = screenshot("gui-after-pick.png")
        changed = (path_mask(image) != before_pick).sum()
        return image if changed > 200 and thick(path_mask(image)) > 50 else None
    after = wait_for(new_path, 45)
    check(after is not None, "after P and Apply a different path is drawn")
    if after is not None:
        top_after = after[VIEW[1]:VIEW[1] + 45, VIEW[0]:VIEW[2]]
        check(numpy.abs(top_after - top).max() > 100,
              "the annotation shows the new length (its pixels changed)")
    status = process.wait(timeout=120)
    check(status == 0, "paraview played TestPluginGuiApply.xml and exited with 0 (got %d)" % status)
finally:
    if process.poll() is None:
        process.kill()
    log.close()

check(os.path.exists(saved), "the path was saved from the GUI")
if os.path.exists(saved):
    gui = read(saved)
    n = gui.GetNumberOfPoints()
    check(n > 2, "the saved path has %d points" % n)
    length = gui.GetFieldData().GetArray("GeodesicLength").GetValue(0)
    file_vertices = [tuple(float(x) for x in line.split()[1:4])
                     for line in open(mesh) if line.startswith("v ")]

    def as_file_point(i):
        # An endpoint on a mesh vertex (the default start) is that vertex of
        # the file, in the file's double precision: the reader's 32-bit copy
        # lies up to 3e-8 off it, where the tool would find a face instead.
        x = gui.GetPoint(i)
        if gui.GetPointData().GetArray("ElementType").GetTuple1(i) != 0:
            return x
        return min(file_vertices, key=lambda v: sum((a - b) ** 2 for a, b in zip(v, x)))
    start, end = as_file_point(0), as_file_point(n - 1)
    # The same path from the command-line tool on the file (double precision).
    cli_file = os.path.join(out, "gui-apply-cli.vtp")
    result = subprocess.run([cli, mesh, "--points", "%r,%r,%r" % start, "%r,%r,%r" % end,
                             "-o", cli_file], capture_output=True, text=True, timeout=120)
    check(result.returncode == 0, "geodesic-path on the same points: " + result.stderr.strip())
    if result.returncode == 0:
        tool = read(cli_file)
        tool_length = tool.GetFieldData().GetArray("GeodesicLength").GetValue(0)
        check(abs(length - tool_length) <= 1e-7 * tool_length,
              "GUI length %.12g equals the tool's %.12g within 1e-7 relative"
              % (length, tool_length))
        check(tool.GetNumberOfPoints() == n, "same number of path points: %d, %d"
              % (n, tool.GetNumberOfPoints()))
        # Same elements: ids differ (the reader splits corners, the tool keeps
        # the file's vertices): the reader's points map to the file vertex
        # they are a 32-bit copy of.
        from vtkmodules.vtkIOGeometry import vtkOBJReader
        obj = vtkOBJReader()
        obj.SetFileName(mesh)
        obj.Update()
        vertices = numpy.array(file_vertices)

        def file_vertex(reader_id):
            x = numpy.array(obj.GetOutput().GetPoint(reader_id))
            distances = numpy.abs(vertices - x).max(axis=1)
            k = int(numpy.argmin(distances))
            return k if distances[k] < 1e-6 else -1

        def elements(data, to_file):
            types = data.GetPointData().GetArray("ElementType")
            ids = data.GetPointData().GetArray("ElementVertices")
            return [(int(types.GetTuple1(i)),
                     sorted(to_file(int(v)) for v in ids.GetTuple(i) if v >= 0))
                    for i in range(data.GetNumberOfPoints())]
        gui_elements = elements(gui, file_vertex)
        tool_elements = elements(tool, lambda v: v)
        for i, (g, t) in enumerate(zip(gui_elements, tool_elements)):
            if g != t:
                print("first difference at path point %d: GUI %s, tool %s" % (i, g, t))
                break
        check(gui_elements == tool_elements, "the same sequence of mesh elements (%d points)" % n)

print("passed" if not failures else "%d check(s) failed" % len(failures))
sys.exit(1 if failures else 0)
