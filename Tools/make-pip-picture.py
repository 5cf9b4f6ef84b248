"""Renders the README's PyVista picture (Data/images/pip-pyvista.png): on
Data/terrain.vtp, PyVista's edge-only geodesic (black) and
surfacegeodesics.geodesic_path (red) between the same two vertices. Run in
the pip virtual environment, with a display:

    xvfb-run -a -s "-screen 0 1024x768x24" build-pip/py311-vtk-newest/bin/python Tools/make-pip-picture.py
"""
import os

import pyvista as pv

import surfacegeodesics

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

terrain = pv.read(os.path.join(ROOT, "Data", "terrain.vtp"))
edges = terrain.geodesic(8085, 3630)
path = surfacegeodesics.geodesic_path(terrain, 8085, 3630)
lift = 0.004 * terrain.length  # keeps the lines above the shaded surface
plotter = pv.Plotter(off_screen=True, window_size=(1000, 640))
plotter.add_mesh(terrain, color="tan", smooth_shading=True)
plotter.add_mesh(edges.translate((0, 0, lift)), color="black", line_width=5, render_lines_as_tubes=True,
                 label="PyVista geodesic() (edges): %.4f" % edges.compute_cell_sizes()["Length"].sum())
plotter.add_mesh(path.translate((0, 0, 2 * lift)), color="red", line_width=6, render_lines_as_tubes=True,
                 label="surfacegeodesics.geodesic_path(): %.4f" % path.field_data["GeodesicLength"][0])
plotter.add_legend(bcolor="white", face=None, size=(0.5, 0.12), loc="upper left")
plotter.camera_position = "xy"
plotter.camera.elevation = -50
plotter.camera.zoom(1.6)
plotter.screenshot(os.path.join(ROOT, "Data", "images", "pip-pyvista.png"))
